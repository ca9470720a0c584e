#pragma once
// Weight statistics of a skinned mesh, for `info`, `check` and the inspector panels.

#include <vector>

#include "core/skinned_mesh.h"

namespace core {

struct JointWeightStats {
    int vertexCount = 0;     // vertices with a non-zero weight on this joint
    float maxWeight = 0.0f;  // largest weight this joint has on any vertex
};

struct InfluenceStats {
    // nonZeroHistogram[k] = vertices with exactly k non-zero influences
    // (influencesPerVertex + 1 entries).
    std::vector<int> nonZeroHistogram;
    float minWeightSum = 0.0f;  // over vertices (1 for a validated mesh, up to rounding)
    float maxWeightSum = 0.0f;
    float minNonZeroWeight = 0.0f;
    int unweightedVertices = 0;  // vertices whose weights are all zero (0 once validated)
};

// Per joint (jointCount entries; jointCount >= mesh.jointCountUsed()).
std::vector<JointWeightStats> jointWeightStats(const SkinnedMesh& mesh, int jointCount);
InfluenceStats influenceStats(const SkinnedMesh& mesh);

}  // namespace core
