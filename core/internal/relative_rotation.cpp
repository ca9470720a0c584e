#include "core/internal/relative_rotation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/skinning/skinning_math.h"

namespace core::internal {

namespace {

glm::dquat worldRotation(const Pose& pose, int joint) {
    return glm::normalize(toDouble(pose.orientations[std::size_t(joint)]));
}

constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace

glm::dquat localRotation(std::span<const int> parents, const Pose& pose, int joint) {
    const int parent = parents[std::size_t(joint)];
    const glm::dquat world = worldRotation(pose, joint);
    if (parent < 0) return world;
    return glm::conjugate(worldRotation(pose, parent)) * world;
}

glm::dquat relativeLocalRotation(std::span<const int> parents, const Pose& bindPose,
                                 const Pose& pose, int joint) {
    return glm::conjugate(localRotation(parents, bindPose, joint)) *
           localRotation(parents, pose, joint);
}

double twistAngleDegrees(const glm::dquat& d, const glm::dvec3& axis) {
    const double along = d.x * axis.x + d.y * axis.y + d.z * axis.z;
    if (along == 0.0 && d.w == 0.0) return 0.0;                // a 180-degree swing: no twist
    double degrees = 2.0 * std::atan2(along, d.w) * kDegrees;  // (-360, 360]
    if (degrees > 180.0) degrees -= 360.0;
    if (degrees <= -180.0) degrees += 360.0;
    return degrees;
}

double rotationAngleDegrees(const glm::dquat& d) {
    const double vector = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return 2.0 * std::atan2(vector, std::abs(d.w)) * kDegrees;
}

}  // namespace core::internal
