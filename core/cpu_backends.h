#pragma once
// The core's CPU skinning backends, registered by registerCpuBackends() in this order:
//   cpu-rigid            each vertex follows its dominant joint only (the lab's starting point);
//   cpu-lbs-seed         the lab's linear blend formula y = sum_k w_k (p_jk + q_jk * x_k) on
//                        the seed data, SIMD (per frame each joint becomes a 3x4 matrix);
//   cpu-lbs-seed-scalar  the same formula as plain scalar code (skinning_job.h SeedLbsJob);
//   cpu-lbs-palette      bind matrices, SIMD and threads (palette_backends.h);
//   cpu-lbs-glm-scalar   bind matrices, the plain GLM loop: the benchmarks' baseline.
// All deform normals with the joints' rotations relative to the bind pose.

#include <memory>

#include "core/palette_backends.h"
#include "core/skinning_backend.h"

namespace core {

std::unique_ptr<SkinningBackend> makeCpuRigidBackend();
std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend();
std::unique_ptr<SkinningBackend> makeCpuLbsSeedScalarBackend();

}  // namespace core
