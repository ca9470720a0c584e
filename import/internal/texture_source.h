#pragma once
// The character's colour texture from its materials. Internal to skinspect_import.

#include <assimp/scene.h>

#include <filesystem>
#include <optional>

#include "core/report.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#include "import/internal/scene_graph.h"

namespace import::internal {

// The diffuse (else base colour) texture of the first material, over the meshes the nodes
// show in node order, that names one: embedded (aiScene::mTextures, "*N" or by file name)
// or a file looked up as written, relative to `modelPath`'s folder, and by its file name
// alone in that folder (for paths from another machine; '\' read as '/'). Sets
// `out.texture` to what was found or why nothing is used; a missing file or further
// different textures (one texture per character) are warnings. nullopt when there is none.
std::optional<ImportedTexture> findTexture(const aiScene& scene, const NodeTable& nodes,
                                           const std::filesystem::path& modelPath,
                                           ImportReport& out, core::Report& report);

}  // namespace import::internal
