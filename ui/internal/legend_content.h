#pragma once
// What the weights legend shows for each display mode: the colours come from
// render/color_ramps.h, the same functions the shaders mirror, so the legend matches the
// viewport; the values (vertex counts, weight sums) come from the character.

#include <QString>
#include <functional>
#include <utility>
#include <vector>

#include "core/character.h"
#include "ui/internal/color_legend.h"
#include "ui/session.h"

namespace ui {

class Comparison;

struct LegendContent {
    std::function<QColor(float)> ramp;  // empty: swatches only
    std::vector<ColorLegend::Tick> ticks;
    std::vector<ColorLegend::Swatch> swatches;
    QString note;  // one or two sentences under the legend
};

// Display modes with their menu / combo text, in menu order.
std::vector<std::pair<Session::DisplayMode, QString>> displayModeNames();
// Per joint, how many vertices have it as their largest weight.
std::vector<int> dominantJointCounts(const core::Character& character);
// `character` may be null (no legend). dominantCounts from dominantJointCounts().
// `comparison` gives the Difference and VolumeChange legends (compare_legend.h); without
// it those modes get a note only.
LegendContent legendContent(Session::DisplayMode mode, const core::Character* character,
                            int heatmapJoint, const std::vector<int>& dominantCounts,
                            Comparison* comparison = nullptr);

}  // namespace ui
