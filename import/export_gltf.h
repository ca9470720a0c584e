#pragma once
// Export of a character and its clips to glTF 2.0 (.gltf with its .bin beside it, or one
// .glb) through Assimp's exporter. docs/import.md lists what the format keeps and what it
// cannot: one bind position per vertex, so influences whose local positions disagree with
// it (the bind residual) are re-derived from the bind pose; polygons become triangles.

#include <filesystem>
#include <span>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/report.h"

namespace import {

// Writes `character` as one skinned mesh (triangles, UV set 0, normals) bound to a node
// hierarchy of its joints (node names = joint names, rest transforms = the bind pose),
// with inverse bind matrices from the bind pose, and each clip as a glTF animation with a
// translation and a rotation key per joint and frame of the clip's key-rate grid
// (Animation::toRaw(): local transforms computed from the world poses there; times k /
// keyRate; scale is not written). Every clip must have the character's joint
// count (asserted). The format follows the extension: ".glb" binary, else ".gltf" + ".bin".
// More than 4 influences per vertex are written as JOINTS_1/WEIGHTS_1 pairs only if
// Assimp supports them; it does not (5.2.5), so vertices keep their 4 largest weights,
// renormalised, with a warning. False with an error naming `path` when Assimp fails.
bool exportGltf(const std::filesystem::path& path, const core::Character& character,
                std::span<const core::Animation> clips, core::Report& report);
// The same for clips held elsewhere (none null).
bool exportGltf(const std::filesystem::path& path, const core::Character& character,
                std::span<const core::Animation* const> clips, core::Report& report);

// True for the extensions exportGltf() writes (.gltf, .glb; case-insensitive).
bool isGltfExportPath(const std::filesystem::path& path);

}  // namespace import
