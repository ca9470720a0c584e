#pragma once
// Pose mode: rotations a user adds to joints by hand, on top of a sampled pose (a clip's or
// the bind pose).
//
// An edit turns joint j about its own origin, in its own frame: the joint's world
// orientation q becomes q * r_j, and every descendant follows rigidly (its position and
// orientation carried by the same world rotation about j's position). So the edit of a
// joint is what its local rotation channel would give if it were multiplied by r_j, as
// Blender's pose mode does. A joint's scale part (Pose::scales) is kept as it is: the edit
// rotates, never scales.
//
// Edits are typed as Euler angles in degrees, applied X first, then Y, then Z about the
// joint's own axes as they turn (intrinsic X-Y-Z: r = Rx * Ry * Rz), the order the Joint
// Inspector's spin boxes read in.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "core/pose.h"
#include "core/skeleton.h"

namespace core {

// The rotation of Euler angles `degrees` (x, y, z), intrinsic X-Y-Z (see above); unit length.
glm::quat eulerEditRotation(const glm::vec3& degrees);

// The Euler angles (degrees, intrinsic X-Y-Z) of a unit rotation: eulerEditRotation() of the
// result gives `rotation` back (to float rounding; either sign of the quaternion). X and Z in
// (-180, 180], Y in [-90, 90]; at Y = +-90 (gimbal lock) Z takes the whole turn and X is 0.
glm::vec3 eulerEditDegrees(const glm::quat& rotation);

// The edit that turns a joint by `worldRotation` (about its own position, in world space) on
// top of how it is posed now: `orientation` is its world orientation with its current edit
// `degrees` applied. What dragging in the viewport about the view axis does.
glm::vec3 editAfterWorldRotation(const glm::quat& orientation, const glm::vec3& degrees,
                                 const glm::quat& worldRotation);

// True when `degrees` is no edit at all (every angle exactly 0).
inline bool isNoEdit(const glm::vec3& degrees) {
    return degrees == glm::vec3(0.0f);
}

// Applies one edit per joint to `pose` in place. `degrees` has skeleton.jointCount() entries
// (asserted) or is empty (no edit); `pose` has skeleton.jointCount() joints (asserted).
// Joints are visited parents first (Skeleton::topologicalOrder()); a joint without an edit
// whose ancestors have none is left bit for bit as it was.
//
// `scratch` holds the per-joint working arrays; it is resized to jointCount entries on first
// use and reused after, so a caller that keeps one (once per frame) does not allocate. The
// overload without it allocates them per call.
struct JointEditScratch {
    std::vector<glm::quat> turn;
    std::vector<glm::vec3> pivot;
    std::vector<unsigned char> moved;
};
void applyJointEdits(const Skeleton& skeleton, std::span<const glm::vec3> degrees, Pose& pose,
                     JointEditScratch& scratch);
void applyJointEdits(const Skeleton& skeleton, std::span<const glm::vec3> degrees, Pose& pose);

}  // namespace core
