#pragma once
// Dual quaternion skinning (kDqsMethod) and its CPU backend cpu-dqs.
//
// L. Kavan, S. Collins, J. Zara, C. O'Sullivan, "Geometric skinning with approximate dual
// quaternion blending", ACM Transactions on Graphics 27(4), 2008.
//
// Per joint, the unit dual quaternion q = r + eps d of the skinning transform
// pose * inverse(bind) (rotation r = q_j conj(q_bind,j), d = 1/2 (0, t) r). Per vertex:
//   b = sum_k s_k w_k q_jk, with s_k = -1 where dot(r_jk, r_j0) < 0 (antipodality resolved
//       against the first, largest-weight influence: palette_mesh.h sorts the slots)
//   b / |real(b)|, then position  y = r x r* + t,  t = 2 (r_w d - d_w r + r x d) (vector parts)
//                 and normal      n = r n_bind r*  (unit: a rotation of a unit normal)
// A blend whose real part has |r|^2 < kDqsDegenerateNorm2 (impossible for non-negative
// weights that sum to 1, where |r| >= the largest weight, but guarded all the same) falls
// back to linear blend skinning for that vertex, and the backend counts it.
//
// Scale (the paper's section 4.1, Blender's "Preserve Volume"): the skinning transform is
// split as D * A (skinning_math.h: bindSpaceStretch), D rigid, A the joint's scale relative
// to its bind pose applied in the bind frame. Each vertex is first moved by the blend of its
// joints' A (weights normalised by their sum; the normal by the blend's cofactor), then by
// the dual quaternion blend of the D. For rigid poses every A is the identity.
// A character's bind pose is checked like the palette method's (acceptsBindPositionForm()).
//
// Per-joint data: kDqsJointFloats floats (std140 vec4[6]):
//   [r.x r.y r.z r.w | d.x d.y d.z d.w | A row 0 | A row 1 | A row 2 | 0 0 0 0]
// with A row i = (A_i0, A_i1, A_i2, translation_i); the padding keeps records 32-byte aligned
// for the SIMD kernel. What the kernels and the GPU dual quaternion shaders read.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/skinning/method_module.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning_backend.h"

namespace core {

inline constexpr int kDqsJointFloats = 24;
inline constexpr float kDqsDegenerateNorm2 = 1e-8f;

extern const MethodModule kDqsMethod;

// The unit dual quaternion of every joint's skinning transform, computed in double and
// stored as float (layout above). out: jointCount * kDqsJointFloats. False, writing nothing,
// when the sizes disagree.
bool computeDqsJointData(const Pose& bindPose, const Pose& pose, std::span<float> out);

// kDqsMethod.reference, also returning how many vertices took the linear blend fallback.
std::size_t referenceDqsCountingFallbacks(const Character& character, const Pose& pose,
                                          std::vector<glm::dvec3>& positions,
                                          std::vector<glm::dvec3>* normals);

extern const BackendInfo kDqsBackendInfo;

// cpu-dqs: the bind-position form, SIMD kernels (run-time dispatch) over worker threads.
// lastFallbackCount() is the number of vertices of the last frame that fell back to LBS.
std::unique_ptr<SkinningBackend> makeCpuDqsBackend();

namespace simd {

// Inputs and outputs of the dual quaternion kernel (palette_mesh.h layouts; slot 0 of each
// vertex is its largest weight). Outputs hold 3 floats per vertex.
struct DqsKernelArgs {
    PaletteLayout layout = PaletteLayout::Packed4;
    const PaletteVertex* packed = nullptr;  // Packed4
    const float* positions = nullptr;       // Wide: 3 per vertex + 1 padding float
    const std::uint16_t* joints = nullptr;  // Wide: slotCount per vertex
    const float* weights = nullptr;         // Wide: slotCount per vertex
    int slotCount = kPackedSlots;
    const float* dualQuaternions = nullptr;  // jointCount * kDqsJointFloats, 32-byte aligned
    const float* bindNormals = nullptr;      // 3 per vertex + kNormalPadding; nullptr: none
    float* outPositions = nullptr;
    float* outNormals = nullptr;                    // written when bindNormals is set
    std::atomic<std::size_t>* fallbacks = nullptr;  // incremented per degenerate vertex
    // Some joint's A differs from the identity: only skinDqsVertex applies it (the SIMD
    // kernels blend the rigid part alone; skinDqsRange must not be given such data).
    bool scaled = false;
};

// Deforms vertices [begin, end) by dual quaternion skinning (see above). Writes exactly the
// 3 floats of each output vertex in the range; allocates nothing.
void skinDqsRange(const DqsKernelArgs& args, std::size_t begin, std::size_t end);

// One vertex by the scalar float code (the SCALAR target and the degenerate fallback use
// it): what every SIMD target must agree with to float rounding.
void skinDqsVertex(const DqsKernelArgs& args, std::size_t vertex);
// skinDqsVertex over [begin, end): the path for scaled poses.
void skinDqsScalarRange(const DqsKernelArgs& args, std::size_t begin, std::size_t end);
// True when some joint record of `jointData` has an A further than 1e-6 from the identity.
bool hasStretch(std::span<const float> jointData);

}  // namespace simd
}  // namespace core
