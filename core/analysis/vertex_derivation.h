#pragma once
// How one vertex's deformed position comes about under a skinning method: per influence
// the joint, its weight, the vertex in that joint's bind frame, and what the influence
// contributes; then the sum. In double, from the method's own formula (what its module's
// reference() computes), so it matches the method's reference exactly:
//  - Rigid: only the dominant influence, contribution p_j + q_j x (weight taken as 1).
//  - LinearBlend (seed form, lbs-seed): w_k (p_jk + q_jk x_k).
//  - LinearBlend (matrix palette, lbs-palette): w_k M_jk y_bind (M the skinning matrix).
//  - DualQuaternion: per influence the joint's unit dual quaternion, the sign s_k (-1 where
//    antipodality against the pivot flipped it: the dominant, largest-weight slot, which
//    is the first slot once palette_mesh.h sorts them), the contribution s_k w_k q_jk
//    (from the term's dual quaternion, weight and `flipped`; its vec3 `contribution` is 0);
//    the blend before and after normalisation, and the position the normalised blend maps
//    the bind position to (with the blend of the joints' stretch A first, dqs.h).
// The module is recognised by its id (kRigidMethod, kLbsSeedMethod, kLbsPaletteMethod,
// kDqsMethod); a module of another id is derived by its family's general form (Rigid,
// DualQuaternion, LinearBlend as the matrix palette).

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"
#include "core/skinning/method_module.h"

namespace core {

struct InfluenceTerm {
    int slot = 0;  // influence slot of the vertex
    int joint = 0;
    double weight = 0.0;           // the mesh's weight (Rigid's formula takes 1 instead)
    glm::dvec3 local{0.0};         // the vertex in the joint's bind frame (the mesh's data)
    glm::dvec3 contribution{0.0};  // Rigid / LinearBlend: this term of the sum; DQS: 0
    // DualQuaternion only:
    glm::dquat dualReal{1.0, 0.0, 0.0, 0.0};
    glm::dquat dualDual{0.0, 0.0, 0.0, 0.0};
    bool flipped = false;  // antipodal to the first influence: added with sign -1
};

struct VertexDerivation {
    int vertex = -1;
    SkinningMethod family = SkinningMethod::LinearBlend;
    const char* methodId = "";  // the module's id
    // The non-zero-weight slots, in slot order (Rigid: the dominant slot alone).
    std::vector<InfluenceTerm> terms;
    glm::dvec3 bindPosition{0.0};
    glm::dvec3 position{0.0};  // the method's result (equals module.reference()'s, to 1e-12)
    // DualQuaternion only: the weighted blend, before and after dividing by |real| (after:
    // left at the identity and zero when `fallback`).
    glm::dquat blendReal{1.0, 0.0, 0.0, 0.0};
    glm::dquat blendDual{0.0, 0.0, 0.0, 0.0};
    glm::dquat normalizedReal{1.0, 0.0, 0.0, 0.0};
    glm::dquat normalizedDual{0.0, 0.0, 0.0, 0.0};
    bool fallback = false;  // the blend degenerated: linear blend was used (dqs.h)
};

// The derivation of `vertex` (0 <= vertex < vertexCount, asserted) of `character` in
// `pose` (its joint count, asserted) under `method`.
VertexDerivation deriveVertex(const Character& character, const Pose& pose,
                              const MethodModule& method, int vertex);

}  // namespace core
