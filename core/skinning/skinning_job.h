#pragma once
// Per-frame scalar CPU skinning jobs on the seed form (ozz style: spans in, spans out,
// validate() then run(); a job owns nothing and allocates nothing).
//
// Seed linear blend skinning (the lab's formula), for vertex v with slots k:
//     y = sum_k w_k (p_jk + q_jk * x_k)
// where p_j / q_j are joint j's posed world position / orientation and x_k the vertex in
// joint j_k's bind frame. Normals use the blended rotation relative to the bind pose:
//     n = normalize(sum_k w_k (d_jk * n_bind)),  d_j = q_j * conj(q_bind_j)
// (with all weights' rotations applied to the same bind normal, this is the linear blend
// of rotation matrices applied to n_bind, renormalised).
// Rigid skinning (the lab's starting point) keeps only each vertex's dominant slot.
// Both read the seed method's per-joint records (seed_form.h, computeSeedJointData()).

#include <cstdint>
#include <glm/vec3.hpp>
#include <span>

#include "core/skinned_mesh.h"

namespace core {

struct SeedLbsJob {
    int influencesPerVertex = kSeedInfluences;
    std::span<const Influence> influences;   // vertexCount * influencesPerVertex;
                                             // joint indices < jointCount
    std::span<const float> joints;           // jointCount * kSeedJointFloats (seed_form.h)
    std::span<const glm::vec3> bindNormals;  // vertexCount (with normals)
    std::span<glm::vec3> outPositions;       // vertexCount
    std::span<glm::vec3> outNormals;         // vertexCount, or empty to skip normals
    bool renormalise = true;                 // false: normals keep the blend's length

    // True when the sizes agree (joint index ranges are the caller's contract).
    bool validate() const;
    // validate(), then deforms. False (writing nothing) when validate() fails.
    bool run() const;
};

struct RigidJob {
    int influencesPerVertex = kSeedInfluences;
    std::span<const Influence> influences;        // as SeedLbsJob
    std::span<const std::uint8_t> dominantSlots;  // vertexCount, slot index of max weight
    std::span<const float> joints;                // as SeedLbsJob
    std::span<const glm::vec3> bindNormals;       // vertexCount (with normals)
    std::span<glm::vec3> outPositions;
    std::span<glm::vec3> outNormals;

    bool validate() const;
    bool run() const;
};

}  // namespace core
