#pragma once
// The core's CPU skinning backends (registered by registerCpuBackends()):
//   cpu-rigid     each vertex follows its dominant joint only (the lab's starting point);
//   cpu-lbs-seed  the lab's linear blend formula y = sum_k w_k (p_jk + q_jk * x_k).
// Both deform normals with the joints' rotations relative to the bind pose.

#include <memory>

#include "core/skinning_backend.h"

namespace core {

std::unique_ptr<SkinningBackend> makeCpuRigidBackend();
std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend();

}  // namespace core
