#pragma once
// Skeleton, bind pose and merged mesh from an Assimp scene. Internal to skinspect_import.

#include <assimp/scene.h>

#include <glm/mat4x4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/report.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#include "import/internal/scene_graph.h"

namespace import::internal {

// Per joint: where it comes from and its bind transform.
struct JointSet {
    core::RawSkeleton skeleton;
    std::vector<int> node;         // node index of each joint, -1 for a bone without node
    std::vector<glm::dmat4> bind;  // world bind matrix (may hold scale/shear)
    core::Pose bindPose;           // rigid part of `bind`, plus its scale part when not 1
};

struct SkinBuild {
    JointSet joints;
    core::RawMesh mesh;
};

// Builds the joint set and the merged raw mesh. `ignoreSkinnedMeshTransform` is the glTF
// rule (skinned vertices are in world space already). Fills the mesh and weight parts of
// `out`. nullopt with an error when nothing usable is left (no mesh with faces) or a
// count overflows; `cancelled()` is polled between meshes (nullopt, no error).
std::optional<SkinBuild> buildSkin(const aiScene& scene, const NodeTable& nodes,
                                   bool ignoreSkinnedMeshTransform, const ImportOptions& options,
                                   const std::function<bool()>& cancelled, ImportReport& out,
                                   core::Report& report, const std::string& file);

// Joints for a file without meshes: every node that has a channel in some animation, with
// all its descendants and ancestors (the root only when it is animated itself).
JointSet animatedNodeJoints(const aiScene& scene, const NodeTable& nodes);

// `v` as printf's %g writes it ("0.5", "-0.25", "nan"): numbers in import messages.
std::string shortNumber(double v);

// Makes node names valid joint names (no blanks or '#', non-empty, unique); returns the
// number changed.
int sanitizeNames(std::vector<std::string>& names);

}  // namespace import::internal
