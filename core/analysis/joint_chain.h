#pragma once
// The matrix chain of one joint at one time, the way an engine composes it: the local TRS
// the clip gives, the parent's world matrix, the joint's world matrix, the inverse bind
// matrix, the skinning matrix world * inverse(bind), its determinant, and what is unusual
// about it (scale other than 1, shear, a negative determinant: a mirrored joint). For
// dual quaternion skinning, the unit dual quaternion of the skinning transform as
// computeDqsJointData() stores it. All in double; matrices column-major (GLM).

#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "core/animation.h"
#include "core/character.h"
#include "core/pose.h"
#include "core/sampling.h"

namespace core {

inline constexpr double kChainScaleTolerance = 1e-5;  // |scale - 1| or shear above: warned

struct JointChain {
    int joint = -1;
    double time = 0.0;
    // The clip's own local transform of the joint's node at `time` (its channels evaluated
    // with the sample options, at the point sample() evaluates them: Interpolation::Nearest
    // and times on a key read the key at or before the time; rest values where a channel is
    // empty). Space World blends world poses between keys, so there the local transform is
    // still the channels' (Local) value and parentWorld * local need not give `world`.
    // Without a clip: the bind pose's transform relative to the parent joint (rotation
    // conj(q_parent) q; the diagonal of the remaining scale part, exact without shear).
    LocalTransform local;
    bool localFromClip = false;
    // World matrices of a pose are T(p) * mat4(mat3(normalize(q)) * Pose::scale(j)).
    glm::dmat4 parentWorld{1.0};  // the parent joint's world matrix (identity for a root)
    glm::dmat4 world{1.0};        // the joint's world matrix in the pose
    glm::dmat4 inverseBind{1.0};  // inverse of the joint's bind world matrix (bind scales too)
    glm::dmat4 skinning{1.0};     // world * inverseBind (= skinningMatrix(), skinning_math.h)
    double determinant = 1.0;     // of the skinning matrix's 3x3 part
    glm::dvec3 worldScale{1.0};   // lengths of the world matrix's 3x3 columns
    bool scaled = false;          // a world scale differs from 1 beyond kChainScaleTolerance
    // The world 3x3 columns are not orthogonal: some |cos| between two of them above the
    // same tolerance.
    bool sheared = false;
    bool mirrored = false;  // determinant < 0
    // The unit dual quaternion of the skinning transform's rigid part D (dqs.h: r = q
    // conj(q_bind), dual 1/2 (0, t) r), in double: what computeDqsJointData() stores as
    // float. The stretch A of scaled poses is not part of it.
    glm::dquat dualReal{1.0, 0.0, 0.0, 0.0};
    glm::dquat dualDual{0.0, 0.0, 0.0, 0.0};
    std::vector<std::string> warnings;  // one sentence each for scaled / sheared / mirrored
};

// The chain of `joint` (0 <= joint < jointCount, asserted) at `time`: the pose is sampled
// from `clip` with `options` (nullptr: the bind pose), exactly as the viewport shows it.
// The clip has the character's joint count (asserted).
JointChain jointChain(const Character& character, const Animation* clip, double time,
                      const SampleOptions& options, int joint);

// The chain as plain text (the Joint Inspector's "Copy", `skinspect-cli info --joint`):
// one block per item, matrices as 4 rows of 4 numbers (%.6f), then the warnings. Layout:
//   joint J NAME (parent P PNAME | root) at T s
//   local (clip | bind pose):  translation / rotation (w x y z) / scale lines
//   parent world: | world: | inverse bind: | skinning = world * inverse bind:  4 rows each
//   determinant D / world scale X Y Z / flags: scaled sheared mirrored | none
//   [dual quaternion (w x y z): real ... / dual ...]    withDualQuaternion only
//   warnings: none | one "  - sentence" line each
std::string formatJointChain(const Character& character, const JointChain& chain,
                             bool withDualQuaternion);

}  // namespace core
