#pragma once
// A character: skeleton, skinned mesh and the pose the mesh was bound in.
//
// The bind pose comes from the .skeleton file when it carries bind transforms, or else is
// fitted from the mesh itself: every influence stores the vertex in its joint's frame, so
// the joint's bind rotation and position are the rigid transform that maps those local
// positions onto the bind positions (see bind_pose_fit.h).

#include <filesystem>
#include <optional>
#include <string>

#include "core/pose.h"
#include "core/report.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"

namespace core {

enum class BindPoseSource { SkeletonFile, FittedFromMesh, Imported };

struct Character {
    std::string name;  // the mesh file's stem
    // The file it was read from, as messages name it ("arm.basemesh", "robot.glb"); empty
    // for characters made in code.
    std::string file;
    Skeleton skeleton;
    SkinnedMesh mesh;
    Pose bindPose;  // skeleton.jointCount() joints
    BindPoseSource bindPoseSource = BindPoseSource::FittedFromMesh;

    // What messages about the character are labelled with: its file, else its name.
    const std::string& messageLabel() const { return file.empty() ? name : file; }
};

// Combines the parts. Errors: a mesh influence pointing past the skeleton, a bind pose of
// another joint count. Without `bindPose` it is fitted from the mesh. nullopt on error.
// `file` (the file the parts were read from, e.g. "arm.basemesh") labels the messages and
// becomes Character::file; without it they are labelled with `name`.
std::optional<Character> buildCharacter(std::string name, Skeleton skeleton, SkinnedMesh mesh,
                                        std::optional<Pose> bindPose, Report& report,
                                        std::string file = {});

// `character` with its mesh replaced by `mesh`, through buildMesh() and buildCharacter() (so
// validated); an independent copy of the skeleton, the bind pose, name and bind-pose source
// kept. For meshes derived from the character's own (benchmark copies, synthetic
// influences): one that does not build is a programmer error (asserted), `what` naming the
// caller in the message.
Character withRebuiltMesh(const Character& character, RawMesh mesh, const char* what);

// Loads `meshPath` (.basemesh) with the skeleton beside it (same directory and stem,
// extension .skeleton) when there is one; without it the joints are flat and named by
// index. nullopt with errors in `report` on any problem in either file.
std::optional<Character> loadCharacter(const std::filesystem::path& meshPath, Report& report);

// The .skeleton path loadCharacter() looks for next to `meshPath`.
std::filesystem::path skeletonPathFor(const std::filesystem::path& meshPath);

// max over vertices of |skinLbs(bind pose) - bind position|, in metres: 0 for a character
// whose local coordinates agree with its bind pose.
float bindResidual(const Character& character);

}  // namespace core

namespace core {

class Animation;

// Whether `animation` can drive `character`: same joint count. False with an error naming
// `file` and both counts otherwise (animations are never remapped silently).
bool checkAnimationFits(const Character& character, const Animation& animation,
                        const std::string& file, Report& report);

}  // namespace core
