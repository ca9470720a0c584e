#pragma once
// Linear blend skinning on a matrix palette (kLbsPaletteMethod) and its CPU backends:
//   cpu-lbs-palette     SIMD kernels (run-time dispatched), one loop per non-zero influence
//                       count (simd/grouped_kernels.h, simd/influence_groups.h), split over
//                       threads (setThreadCount, simd/vertex_parallel.h);
//   cpu-lbs-glm-scalar  the plain GLM loop on the same data (palette_glm_loop.h), compiled
//                       -O3 per instruction set, single-threaded: the benchmarks' baseline.
//
// The method: per joint the skinning matrix S_j = pose_j * inverse(bind_j) (a rigid 3x4
// transform), per vertex y = (sum_k w_k S_jk) b on the bind position b, and normals
// n = normalize(R(sum_k w_k S_jk) n_bind) (not normalised for NormalLength::Unnormalised).
// It equals the seed formula when every influence's
// local position is the bind position in its joint's bind frame, which accepts() checks
// (palette_mesh.h, acceptsBindPositionForm()).
//
// Per-joint data: kMatrixFloats floats, S_j as a column-major glm::mat4
// [c0.xyz 0 | c1.xyz 0 | c2.xyz 0 | t.xyz 1] (64 bytes): what the SIMD kernels, the GLM loop
// and the GPU palette / compute shaders (std140 mat4) all read.

#include <memory>
#include <span>

#include "core/skinning/method_module.h"
#include "core/skinning_backend.h"

namespace core {

extern const MethodModule kLbsPaletteMethod;

// S_j of every joint of `pose`, computed in double and stored as float (layout above).
// out: jointCount * kMatrixFloats floats. False, writing nothing, when the sizes disagree.
bool computePaletteJointData(const Pose& bindPose, const Pose& pose, std::span<float> out);

extern const BackendInfo kPaletteBackendInfo;
extern const BackendInfo kGlmScalarBackendInfo;

// influencePaths=false keeps every vertex padded to the mesh's slot count, in mesh order
// (one loop for all vertices): the benchmarks' "4-slot" comparison. The registry's
// cpu-lbs-palette runs the influence-count paths (simd/influence_groups.h) on characters
// where they pay (simd::influencePathsPay(): vertices average at least one zero slot).
std::unique_ptr<SkinningBackend> makeCpuLbsPaletteBackend(bool influencePaths = true);
std::unique_ptr<SkinningBackend> makeCpuLbsGlmScalarBackend();

}  // namespace core
