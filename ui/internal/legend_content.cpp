#include "ui/internal/legend_content.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/mesh_stats.h"
#include "render/color_ramps.h"
#include "ui/internal/compare_legend.h"
#include "ui/internal/format.h"

namespace ui {

namespace {

using Mode = Session::DisplayMode;
constexpr float kErrorLogMin = -6.0f;  // weightErrorColor's ramp spans 1e-6 .. 1e-2
constexpr float kErrorLogSpan = 4.0f;

QString tr(const char* text) {
    return QCoreApplication::translate("ui::legend", text);
}
QString vertices(int n) {
    return countOf(n, tr("vertex"), tr("vertices"));
}

QColor toQColor(const glm::vec3& c) {
    return QColor::fromRgbF(c.r, c.g, c.b);
}

LegendContent heatmap(const core::Character& c, int joint) {
    LegendContent out;
    out.ramp = [](float t) { return toQColor(render::weightColor(t)); };
    for (int i = 0; i <= 4; ++i) out.ticks.push_back({i / 4.0f, QString::number(i / 4.0, 'f', 2)});
    out.swatches.push_back({toQColor(render::kZeroWeightColor), tr("weight 0: not influenced")});
    const std::vector<core::JointWeightStats> stats =
        core::jointWeightStats(c.mesh, c.skeleton.jointCount());
    const core::JointWeightStats s = joint < static_cast<int>(stats.size())
                                         ? stats[static_cast<size_t>(joint)]
                                         : core::JointWeightStats{};
    out.note = tr("%1 influences %2, largest weight %3. Below %4 the colour fades into the "
                  "grey.")
                   .arg(jointName(c.skeleton, joint), vertices(s.vertexCount))
                   .arg(static_cast<double>(s.maxWeight), 0, 'f', 3)
                   .arg(double(render::kWeightFadeBand));
    return out;
}

// The chosen joint first (its colour is the one the user looks for), then the joints that
// dominate the most vertices.
LegendContent dominant(const core::Character& c, int chosen, const std::vector<int>& counts) {
    LegendContent out;
    std::vector<int> joints(counts.size());
    std::iota(joints.begin(), joints.end(), 0);
    joints.erase(std::remove_if(joints.begin(), joints.end(),
                                [&](int j) { return counts[static_cast<size_t>(j)] == 0; }),
                 joints.end());
    const int dominating = static_cast<int>(joints.size());
    std::stable_sort(joints.begin(), joints.end(), [&](int a, int b) {
        if ((a == chosen) != (b == chosen)) return a == chosen;
        return counts[static_cast<size_t>(a)] > counts[static_cast<size_t>(b)];
    });
    const std::vector<glm::vec3> colors = render::jointColors(c.skeleton.parents());
    for (size_t i = 0; i < joints.size(); ++i) {
        const int j = joints[i];
        out.swatches.push_back(
            {toQColor(colors[static_cast<size_t>(j)]),
             QStringLiteral("%1: %2").arg(jointName(c.skeleton, j),
                                          vertices(counts[static_cast<size_t>(j)]))});
    }
    out.note = tr("Each vertex in its largest-weight joint's colour (%1; the selected one "
                  "first, then by vertices).")
                   .arg(countOf(dominating, tr("joint"), tr("joints")));
    return out;
}

LegendContent influences(const core::Character& c) {
    LegendContent out;
    const core::InfluenceStats stats = core::influenceStats(c.mesh);
    for (size_t k = 1; k < stats.nonZeroHistogram.size(); ++k) {
        const int n = stats.nonZeroHistogram[k];
        out.swatches.push_back(
            {toQColor(render::influenceCountColor(static_cast<int>(k))),
             QStringLiteral("%1: %2").arg(
                 countOf(static_cast<int>(k), tr("influence"), tr("influences")), vertices(n))});
    }
    out.note = tr("Number of non-zero weights per vertex (the format stores %1 slots).")
                   .arg(c.mesh.influencesPerVertex());
    return out;
}

LegendContent weightError(const core::Character& c) {
    LegendContent out;
    out.ramp = [](float t) {
        return toQColor(
            render::weightErrorColor(std::pow(10.0f, kErrorLogMin + kErrorLogSpan * t)));
    };
    out.ticks = {{0.0f, QStringLiteral("≤1e-6")},
                 {0.25f, QStringLiteral("1e-5")},
                 {0.5f, QStringLiteral("1e-4")},
                 {0.75f, QStringLiteral("1e-3")},
                 {1.0f, QStringLiteral("≥1e-2")}};
    const core::InfluenceStats stats = core::influenceStats(c.mesh);
    const double worst =
        std::max(std::abs(stats.maxWeightSum - 1.0f), std::abs(stats.minWeightSum - 1.0f));
    out.note =
        tr("|Σ weights − 1| per vertex, log scale. This mesh: sums in [%1, %2], worst error %3.")
            .arg(static_cast<double>(stats.minWeightSum), 0, 'f', 6)
            .arg(static_cast<double>(stats.maxWeightSum), 0, 'f', 6)
            .arg(worst, 0, 'g', 3);
    return out;
}

}  // namespace

std::vector<std::pair<Session::DisplayMode, QString>> displayModeNames() {
    return {{Mode::Shaded, tr("Shaded")},
            {Mode::Wireframe, tr("Wireframe")},
            {Mode::WeightHeatmap, tr("Weight heatmap (one joint)")},
            {Mode::DominantJoint, tr("Dominant joint")},
            {Mode::InfluenceCount, tr("Influence count")},
            {Mode::WeightError, tr("Weight-sum error")},
            {Mode::Difference, tr("Difference |A − B| (Compare)")},
            {Mode::VolumeChange, tr("Volume change")}};
}

std::vector<int> dominantJointCounts(const core::Character& character) {
    std::vector<int> counts(static_cast<size_t>(character.skeleton.jointCount()), 0);
    const core::SkinnedMesh& mesh = character.mesh;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const auto joint = mesh.influences(v)[static_cast<size_t>(mesh.dominantSlot(v))].joint;
        if (joint < counts.size()) ++counts[joint];
    }
    return counts;
}

LegendContent legendContent(Session::DisplayMode mode, const core::Character* character,
                            int heatmapJoint, const std::vector<int>& dominantCounts,
                            Comparison* comparison) {
    if (!character) return {};
    switch (mode) {
        case Mode::WeightHeatmap:
            return heatmap(*character, heatmapJoint);
        case Mode::DominantJoint:
            return dominant(*character, heatmapJoint, dominantCounts);
        case Mode::InfluenceCount:
            return influences(*character);
        case Mode::WeightError:
            return weightError(*character);
        case Mode::Difference:
            if (comparison) return differenceLegend(*comparison);
            break;
        case Mode::VolumeChange:
            if (comparison) return volumeLegend(*comparison);
            break;
        case Mode::Shaded:
        case Mode::Wireframe:
            break;
    }
    LegendContent out;
    out.note = tr("Choose a weight mode to colour the mesh by its skin weights.");
    return out;
}

}  // namespace ui
