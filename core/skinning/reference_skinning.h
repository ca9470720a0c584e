#pragma once
// Double-precision linear blend skinning (the seed formula, as in skinning_job.h), written
// for clarity rather than speed. Tests compare every fast path against it, and
// bindResidual() uses it so that float round-off in the backends does not hide in it.

#include <glm/vec3.hpp>
#include <vector>

#include "core/pose.h"
#include "core/skinned_mesh.h"

namespace core {

// Deforms `mesh` for `pose`. positions is resized to vertexCount. normals (optional) is
// resized too and filled with normalize(sum_k w_k (q_jk conj(qbind_jk)) n_bind), which
// needs `bindPose`; pass nullptr for either to skip normals. pose (and bindPose) must have
// at least mesh.jointCountUsed() joints (asserted).
void referenceSkinLbs(const SkinnedMesh& mesh, const Pose& pose, std::vector<glm::dvec3>& positions,
                      const Pose* bindPose = nullptr, std::vector<glm::dvec3>* normals = nullptr);

}  // namespace core
