#pragma once
// Turning Z-up scenes Y up (ImportOptions::convertToYUp). Internal to skinspect_import.

#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "core/report.h"
#include "import/import_scene.h"

namespace import::internal {

// The rotation that makes the scene Y up, or nullopt when its metadata does not say Z up:
// FBX UpAxis = 2, with its sign. Collada is handled by Assimp itself. Formats that are Z up
// only by convention (Quake and Half-Life MDL, MD5, SMD) are not turned: the test models of
// those formats are modelled Y up (man.mdl stands along +Y), so the convention cannot be
// relied on. `why` says what the file states.
std::optional<glm::dquat> yUpRotation(const ImportReport& report, std::string& why);

// Rotates everything world-space in `scene` by `r`: the bind positions, the bind pose, the
// clips' root nodes (rest, translation and rotation keys with their tangents) and the
// animation-only rest pose. Influence local positions live in
// joint frames and do not change, so the deformed mesh is rotated exactly. False with an
// error when a rebuilt object fails validation (it cannot for a valid scene).
bool rotateScene(ImportedScene& scene, const glm::dquat& r, core::Report& report,
                 const std::string& file);

}  // namespace import::internal
