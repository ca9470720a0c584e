#include "core/mesh_stats.h"

#include <algorithm>
#include <limits>

#include "core/assert.h"

namespace core {

std::vector<JointWeightStats> jointWeightStats(const SkinnedMesh& mesh, int jointCount) {
    SKIN_ASSERT(jointCount >= mesh.jointCountUsed(), "core::jointWeightStats(): joint count");
    std::vector<JointWeightStats> stats(static_cast<size_t>(jointCount));
    for (const Influence& in : mesh.influences()) {
        if (in.weight <= 0.0f) continue;
        JointWeightStats& s = stats[in.joint];
        ++s.vertexCount;
        s.maxWeight = std::max(s.maxWeight, in.weight);
    }
    return stats;
}

InfluenceStats influenceStats(const SkinnedMesh& mesh) {
    InfluenceStats s;
    s.nonZeroHistogram.assign(static_cast<size_t>(mesh.influencesPerVertex() + 1), 0);
    s.minWeightSum = std::numeric_limits<float>::max();
    s.maxWeightSum = mesh.vertexCount() > 0 ? std::numeric_limits<float>::lowest() : 0.0f;
    s.minNonZeroWeight = std::numeric_limits<float>::max();
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        int nonZero = 0;
        float sum = 0.0f;
        for (const Influence& in : mesh.influences(v)) {
            sum += in.weight;
            if (in.weight > 0.0f) {
                ++nonZero;
                s.minNonZeroWeight = std::min(s.minNonZeroWeight, in.weight);
            }
        }
        ++s.nonZeroHistogram[static_cast<size_t>(nonZero)];
        if (nonZero == 0) ++s.unweightedVertices;
        s.minWeightSum = std::min(s.minWeightSum, sum);
        s.maxWeightSum = std::max(s.maxWeightSum, sum);
    }
    if (mesh.vertexCount() == 0) s.minWeightSum = 0.0f;
    if (s.minNonZeroWeight == std::numeric_limits<float>::max()) s.minNonZeroWeight = 0.0f;
    return s;
}

}  // namespace core
