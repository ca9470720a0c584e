#pragma once
// Wavefront OBJ export of a (deformed) mesh: positions, normals and UVs per vertex, the
// mesh's polygons as faces "f v/vt/vn ...". Used by `skinspect-cli skin` and the app's
// Export Deformed Mesh.

#include <filesystem>
#include <glm/vec3.hpp>
#include <span>
#include <string>

#include "core/report.h"
#include "core/skinned_mesh.h"

namespace core::io {

// OBJ text for `mesh`'s topology and UVs with the given positions and normals
// (mesh.vertexCount() entries each; normals may be empty to leave them out).
// `comment` (optional) goes in a leading '#' line.
std::string writeObj(const SkinnedMesh& mesh, std::span<const glm::vec3> positions,
                     std::span<const glm::vec3> normals, const std::string& comment = {});
bool writeObjFile(const std::filesystem::path& path, const SkinnedMesh& mesh,
                  std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                  const std::string& comment, Report& report);

}  // namespace core::io
