#pragma once
// Number and name formatting shared by the docks, so every panel writes vectors, angles
// and joints the same way.

#include <QString>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/skeleton.h"

namespace ui {

// x with fixed decimals; a value that rounds to zero prints without a minus sign.
QString formatNumber(float x, int decimals = 4);
// "1 vertex", "3 vertices": the count with the singular or plural noun.
QString countOf(int n, const QString& singular, const QString& plural);
// "(0.1234, -1.0000, 2.5000)": fixed decimals, sign column kept.
QString formatVec(const glm::vec3& v, int decimals = 4);
// "(x, y, z, w)" in the seed files' xyzw order.
QString formatQuat(const glm::quat& q, int decimals = 4);
// Euler angles (X, then Y, then Z, as glm::eulerAngles) in degrees: "(12.3°, -4.0°, 0.0°)".
QString formatEulerDegrees(const glm::quat& q);
// The rotation angle of a unit quaternion, in [0, 180] degrees.
double rotationAngleDegrees(const glm::quat& q);
// The joint's name, or "joint N" for an index outside the skeleton.
QString jointName(const core::Skeleton& skeleton, int joint);
// "none" or "hand_l #12, hand_r #13" (the first few, then "and N more"). With `links`,
// rich text where each name is an <a href="index"> link.
QString childList(const core::Skeleton& skeleton, int joint, bool links = false);

}  // namespace ui
