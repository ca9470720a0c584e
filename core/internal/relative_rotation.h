#pragma once
// A joint's local rotation relative to the bind pose, and its twist about an axis: the one
// definition twist.h and collapse_check.h share. Internal to core (analysis/).

#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/pose.h"

namespace core::internal {

// local_j = conj(world_parent) * world_j of `pose` (world_parent the identity for a root),
// from the float orientations normalised in double. `parents` has one entry per joint.
glm::dquat localRotation(std::span<const int> parents, const Pose& pose, int joint);

// d = conj(bindLocal_j) * poseLocal_j: the rotation the joint made in its own bind frame.
glm::dquat relativeLocalRotation(std::span<const int> parents, const Pose& bindPose,
                                 const Pose& pose, int joint);

// 2 atan2(d.xyz . axis, d.w) in degrees, wrapped to (-180, 180]; 0 for a zero axis.
double twistAngleDegrees(const glm::dquat& d, const glm::dvec3& axis);

// The angle of rotation d in degrees, [0, 180] (q and -q alike).
double rotationAngleDegrees(const glm::dquat& d);

}  // namespace core::internal
