#pragma once
// A skinning method as one module: the single source of truth of what the method needs, what
// it computes per joint each frame and what it computes per vertex (in double precision, for
// tests). Every backend of a method, CPU or GPU, goes through its module:
//
//   accepts(character, report)       the method's one precondition check; backends call it
//                                    in prepare() and add only device limits of their own
//   computeJointData(bind, pose, out) the one per-frame builder of per-joint data into a
//                                    flat float array (floatsPerJoint floats per joint,
//                                    vec4-aligned so that std140 / std430 blocks take the
//                                    same bytes); CPU kernels read it, GPU backends upload it
//   reference(character, pose, ...)  the method in double precision, written for clarity:
//                                    what the conformance test compares every backend with
//
// Modules: kRigidMethod (rigid.h), kLbsSeedMethod (lbs_seed.h), kLbsPaletteMethod
// (lbs_palette.h), kDqsMethod (dqs.h). Adding a method: docs/adding-a-skinning-method.md.

#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"
#include "core/report.h"

namespace core {

enum class SkinningMethod { Rigid, LinearBlend, DualQuaternion };

const char* toString(SkinningMethod method);

struct MethodModule {
    const char* id;     // stable identifier, e.g. "lbs-palette"
    const char* label;  // for people, e.g. "linear blend, matrix palette"
    SkinningMethod family = SkinningMethod::LinearBlend;
    int floatsPerJoint = 4;  // a multiple of 4

    // True when the method can deform `character` exactly as its reference does; false with
    // an error in `report` naming the character and the numbers found.
    bool (*accepts)(const Character& character, Report& report) = nullptr;

    // Writes the per-joint data of `pose` (relative to `bindPose`) into `out`:
    // jointCount * floatsPerJoint floats. False, writing nothing, when the two poses or
    // `out` disagree in size. Allocates nothing.
    bool (*computeJointData)(const Pose& bindPose, const Pose& pose,
                             std::span<float> out) = nullptr;

    // Deforms `character` for `pose` in double precision. positions (and normals, unless
    // nullptr) are resized to the vertex count. The pose has the character's joint count
    // (asserted).
    void (*reference)(const Character& character, const Pose& pose,
                      std::vector<glm::dvec3>& positions,
                      std::vector<glm::dvec3>* normals) = nullptr;

    // True for methods whose formula assumes rigid joints (the seed form): they are exact
    // only where every joint's scale relative to its bind pose is 1 (acceptsClip()).
    bool rigidJointsOnly = false;
};

class Animation;

// Where a clip scales a joint relative to the character's bind pose (skinning_math.h:
// relativeScale): the first joint and key, over all keys of the clip, whose relative scale
// differs from the identity by more than 1e-6; `largest` is its largest entry difference.
struct ScaledJoint {
    int joint = -1;
    int key = 0;
    double time = 0.0;
    double largest = 0.0;
};
std::optional<ScaledJoint> findScaledJoint(const Character& character, const Animation& clip);

// True unless `module` is rigidJointsOnly and `clip` scales a joint (findScaledJoint): then
// false with an error naming the method, the joint, the time and the scale found.
bool acceptsClip(const MethodModule& module, const Character& character, const Animation& clip,
                 Report& report);

// Floats of per-joint data `module` needs for `jointCount` joints.
inline std::size_t jointDataFloats(const MethodModule& module, int jointCount) {
    return static_cast<std::size_t>(module.floatsPerJoint) * static_cast<std::size_t>(jointCount);
}

// The check every module's accepts() starts with: the bind pose has the skeleton's joint
// count. False with an error naming the character and `method` otherwise.
bool bindPoseFitsSkeleton(const Character& character, const char* method, Report& report);

}  // namespace core
