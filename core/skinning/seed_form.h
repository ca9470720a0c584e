#pragma once
// The methods on the seed's own data (per influence: joint, weight, the vertex in that
// joint's bind frame), and their CPU backends:
//
//   kLbsSeedMethod  linear blend with the lab's formula y = sum_k w_k (p_jk + q_jk x_k);
//                   normals n = normalize(sum_k w_k d_jk n_bind), d_j = q_j conj(q_bind,j)
//                   backends cpu-lbs-seed (SIMD: each joint record expanded into the
//                   matrices [R(q_j) | p_j] and [R(d_j) | 0] per frame) and
//                   cpu-lbs-seed-scalar (skinning_job.h SeedLbsJob, the formula as written)
//   kRigidMethod    each vertex follows its dominant joint only (the lab's starting point):
//                   backend cpu-rigid (RigidJob)
//
// Both share the per-joint record (kSeedJointFloats floats, std140 vec4[3]):
//   [p.x p.y p.z 1 | q.x q.y q.z q.w | d.x d.y d.z d.w]
// with p_j, q_j the posed world position and (normalised) orientation and d_j the rotation
// from the bind pose. The GPU seed shader's uniform block holds the same bytes.

#include <memory>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/skinning/method_module.h"
#include "core/skinning_backend.h"

namespace core {

inline constexpr int kSeedJointFloats = 12;
inline constexpr int kSeedPositionOffset = 0;        // p.xyz, then 1
inline constexpr int kSeedOrientationOffset = 4;     // q.xyzw
inline constexpr int kSeedNormalRotationOffset = 8;  // d.xyzw

extern const MethodModule kLbsSeedMethod;
extern const MethodModule kRigidMethod;

// The seed record of every joint of `pose` (see above). out: jointCount * kSeedJointFloats.
// False, writing nothing, when the sizes disagree.
bool computeSeedJointData(const Pose& bindPose, const Pose& pose, std::span<float> out);

// The seed formula (kLbsSeedMethod.reference): double-precision LBS of the character's seed
// data, normals included (reference_skinning.h, referenceSkinLbs()).
void referenceSeedLbs(const Character& character, const Pose& pose,
                      std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>* normals);

// One matrix [R(q) | p] in the kMatrixFloats layout of palette_mesh.h (q normalised first).
void writeRigidMatrix(const glm::quat& q, const glm::vec3& p, float* out);

extern const BackendInfo kRigidBackendInfo;
extern const BackendInfo kSeedBackendInfo;
extern const BackendInfo kSeedScalarBackendInfo;

std::unique_ptr<SkinningBackend> makeCpuRigidBackend();
// influencePaths=false: the padded slots in mesh order, as makeCpuLbsPaletteBackend().
std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend(bool influencePaths = true);
std::unique_ptr<SkinningBackend> makeCpuLbsSeedScalarBackend();

}  // namespace core
