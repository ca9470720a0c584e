#include "ui/internal/compare_legend.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "core/analysis/volume_change.h"
#include "render/color_ramps.h"
#include "ui/comparison.h"
#include "ui/session.h"

namespace ui {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ui::compareLegend", text);
}

QColor toQColor(const glm::vec3& c) {
    return QColor::fromRgbF(c.r, c.g, c.b);
}

}  // namespace

QString formatMillimetres(double metres) {
    const double mm = metres * 1000.0;
    if (mm == 0.0) return QStringLiteral("0 mm");
    const double size = std::abs(mm);
    if (size >= 100.0) return QStringLiteral("%1 mm").arg(mm, 0, 'f', 0);
    if (size >= 10.0) return QStringLiteral("%1 mm").arg(mm, 0, 'f', 1);
    if (size >= 0.1) return QStringLiteral("%1 mm").arg(mm, 0, 'f', 2);
    return QStringLiteral("%1 mm").arg(mm, 0, 'g', 3);
}

QString formatPercent(double fraction) {
    const double percent = fraction * 100.0;
    if (percent == 0.0) return QStringLiteral("0 %");
    const double size = std::abs(percent);
    if (size >= 10.0) return QStringLiteral("%1 %").arg(percent, 0, 'f', 1);
    if (size >= 0.01) return QStringLiteral("%1 %").arg(percent, 0, 'f', 2);
    return QStringLiteral("%1 %").arg(percent, 0, 'g', 2);
}

QString formatAreaRatio(float log2Ratio) {
    if (log2Ratio <= core::kCollapsedLogRatio) return tr("collapsed");
    if (log2Ratio == -1.0f) return QStringLiteral("½×");
    if (log2Ratio == 0.0f) return QStringLiteral("1×");
    const double ratio = std::exp2(static_cast<double>(log2Ratio));
    return QStringLiteral("%1×").arg(ratio, 0, 'g', ratio < 10.0 ? 2 : 3);
}

LegendContent differenceLegend(Comparison& comparison) {
    LegendContent out;
    const QString error = comparison.errorString();
    if (!error.isEmpty()) {
        out.swatches.push_back({toQColor(render::kNoScalarColor), tr("no difference computed")});
        out.note = error;
        return out;
    }
    const double max = comparison.displayMaxMetres();
    const double size = comparison.modelSize();
    const auto fmax = static_cast<float>(max);
    out.ramp = [fmax](float t) {
        return toQColor(render::sequentialScalarColor(t * fmax, 0.0f, fmax));
    };
    out.ticks = {
        {0.0f, QStringLiteral("0")},
        {0.5f, formatMillimetres(max / 2.0)},
        {1.0f, size > 0.0 ? tr("%1 · %2").arg(formatMillimetres(max), formatPercent(max / size))
                          : formatMillimetres(max)}};
    if (!comparison.isAutoRange())
        out.swatches.push_back({toQColor(render::kScalarAboveMaxColor),
                                tr("above %1: clamped").arg(formatMillimetres(max))});
    const core::DifferenceStats& stats = comparison.stats();
    out.note =
        tr("|A − B| per vertex, %1 vs %2 (%3). Largest now %4, %5 of the model's size (%6 m).")
            .arg(comparison.backendA(), comparison.backendB(),
                 comparison.isAutoRange() ? tr("range: 0 to the largest") : tr("fixed range"),
                 formatMillimetres(stats.maxDistance),
                 size > 0.0 ? formatPercent(stats.maxDistance / size) : QStringLiteral("–"))
            .arg(size, 0, 'f', 3);
    return out;
}

LegendContent volumeLegend(Comparison& comparison) {
    LegendContent out;
    const float range = Comparison::kVolumeRangeLog2;
    out.ramp = [range](float t) {
        return toQColor(render::divergingScalarColor((2.0f * t - 1.0f) * range, -range, range));
    };
    out.ticks = {{0.0f, formatAreaRatio(-range)},
                 {0.5f, formatAreaRatio(0.0f)},
                 {1.0f, formatAreaRatio(range)}};
    out.swatches = {{toQColor(render::kDivergingBelowMinColor),
                     tr("below %1: clamped (shrinks)").arg(formatAreaRatio(-range))},
                    {toQColor(render::kDivergingAboveMaxColor),
                     tr("above %1: clamped (grows)").arg(formatAreaRatio(range))}};
    const std::span<const float> values = comparison.volumeLogRatio();
    if (values.empty()) {
        out.note = tr("Ring area in the pose over the bind shape.");
        return out;
    }
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    out.note = tr("Area of each vertex's ring of triangles in the pose over the bind shape (log "
                  "scale), the active method (%1) deformed on the CPU. Now from %2 to %3.")
                   .arg(comparison.session()->backendName(), formatAreaRatio(*low),
                        formatAreaRatio(*high));
    return out;
}

}  // namespace ui
