#pragma once
// Twist of a joint about its bone axis, relative to the bind pose (swing-twist
// decomposition: P. Dobrowolski, "Swing-twist decomposition in Clifford algebra",
// arXiv:1506.05481, 2015).
//
// The bone axis of joint j is, in j's bind frame, the direction from j to its child (the
// mean direction over its children when it has several, each weighted by one; for a leaf,
// the direction from its parent to j). Children at j's own position (bones shorter than
// 1e-9 m) count for nothing; where no child gives a direction (or their directions cancel),
// the direction from the parent is used. The relative local rotation is
//   d = conj(bindLocal_j) * poseLocal_j,   local_j = conj(world_parent) * world_j
// (world_parent the identity for a root), and its twist about the axis a is the rotation
// (d.w, (d.xyz . a) a) normalised: the twist angle is 2 atan2(d.xyz . a, d.w), wrapped to
// (-180, 180] degrees (q and -q read the same). Orientations are normalised in double
// first; scale is ignored. A twist of exactly 180 degrees may read -179.99999 after float
// rounding of the pose. A joint whose axis is undefined (zero-length bones everywhere) has
// twist 0.

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"

namespace core {

// The bone axis of every joint in its own bind frame (unit, or zero when undefined), from
// the character's skeleton and bind pose. jointCount entries.
std::vector<glm::dvec3> boneAxes(const Character& character);

// Splits a rotation q into swing * twist with twist about the unit axis `axis`. Returns
// the twist (unit); swing = q * conj(twist). For q perpendicular to the axis (a 180-degree
// swing) the twist is the identity.
glm::dquat twistAbout(const glm::dquat& q, const glm::dvec3& axis);

// The twist angle in degrees, (-180, 180], of joint `joint` of `pose` relative to the
// character's bind pose, about `axes[joint]` (boneAxes()). pose has the character's joint
// count (asserted).
double twistDegrees(const Character& character, std::span<const glm::dvec3> axes, const Pose& pose,
                    int joint);

// Every joint's twist (degrees) into `out` (jointCount entries). Allocates nothing.
void twistDegrees(const Character& character, std::span<const glm::dvec3> axes, const Pose& pose,
                  std::span<double> out);

}  // namespace core
