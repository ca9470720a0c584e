#pragma once
// Posed OBJ export for previews (docs/images): the seed's linear blend skinning
// y = sum_k w_k (p_jk + q_jk x_k), written with the UVs and a material using the texture.

#include <filesystem>
#include <string>

#include "core/pose.h"
#include "core/skinned_mesh.h"

namespace chargen {

// Writes `path` (and `path` with extension .mtl naming `texture`, when not empty).
bool writePosedObj(const std::filesystem::path& path, const core::SkinnedMesh& mesh,
                   const core::Pose& pose, const std::string& texture);

}  // namespace chargen
