#pragma once
// The legends of the Compare display modes, and the number formats the Compare panel
// shares with them. Colours come from render/color_ramps.h (what the shader mirrors).
//
// Difference: viridis from 0 to Comparison::displayMaxMetres(), ticks in millimetres, the
// top one also in % of the model's size (SkinnedMesh::size()); with a fixed range the
// clamp colour of what lies beyond it. VolumeChange: the diverging ramp over
// ±Comparison::kVolumeRangeLog2, labelled as area ratios (½×, 1×, 2×), with the clamp
// colours beyond both ends.

#include <QString>

#include "ui/internal/legend_content.h"

namespace ui {

class Comparison;

// Metres as millimetres with the precision the size calls for: "23.4 mm", "0.85 mm",
// "0.000123 mm", "0 mm".
QString formatMillimetres(double metres);
// A fraction as a percentage: "1.31 %", "12.5 %", "0.0042 %".
QString formatPercent(double fraction);
// A log2 area ratio as a ratio: "½×", "1×", "2×", "0.23×"; "collapsed" at
// core::kCollapsedLogRatio.
QString formatAreaRatio(float log2Ratio);

LegendContent differenceLegend(Comparison& comparison);
LegendContent volumeLegend(Comparison& comparison);

}  // namespace ui
