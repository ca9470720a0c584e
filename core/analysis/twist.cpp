// Twist about the bone axis (see twist.h): swing-twist decomposition, P. Dobrowolski,
// "Swing-twist decomposition in Clifford algebra", arXiv:1506.05481, 2015.

#include "core/analysis/twist.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/assert.h"
#include "core/internal/relative_rotation.h"
#include "core/skinning/skinning_math.h"

namespace core {

namespace {

constexpr double kMinBoneLength = 1e-9;  // metres: shorter bones give no direction

// The unit world direction from `from` to `to` in the bind pose, or zero for a zero bone.
glm::dvec3 bindDirection(const Pose& bind, int from, int to) {
    const glm::dvec3 d =
        glm::dvec3(bind.positions[std::size_t(to)]) - glm::dvec3(bind.positions[std::size_t(from)]);
    const double length = glm::length(d);
    return length > kMinBoneLength ? d / length : glm::dvec3(0.0);
}

// The world bone direction of `joint`: the mean of its children's unit directions, else
// (a leaf, or children all at the joint) the direction from its parent.
glm::dvec3 worldBoneDirection(const Character& character, int joint) {
    glm::dvec3 sum(0.0);
    for (int child : character.skeleton.children(joint))
        sum += bindDirection(character.bindPose, joint, child);
    if (glm::length(sum) > kMinBoneLength) return glm::normalize(sum);
    const int parent = character.skeleton.parent(joint);
    return parent >= 0 ? bindDirection(character.bindPose, parent, joint) : glm::dvec3(0.0);
}

}  // namespace

std::vector<glm::dvec3> boneAxes(const Character& character) {
    const int joints = character.skeleton.jointCount();
    SKIN_ASSERT(character.bindPose.jointCount() == joints,
                "core::boneAxes(): the bind pose and the skeleton differ in joint count");
    std::vector<glm::dvec3> axes(std::size_t(joints), glm::dvec3(0.0));
    for (int j = 0; j < joints; ++j) {
        const glm::dvec3 world = worldBoneDirection(character, j);
        if (world == glm::dvec3(0.0)) continue;
        const glm::dquat bind =
            glm::normalize(toDouble(character.bindPose.orientations[size_t(j)]));
        axes[std::size_t(j)] = glm::normalize(rotateDouble(glm::conjugate(bind), world));
    }
    return axes;
}

glm::dquat twistAbout(const glm::dquat& q, const glm::dvec3& axis) {
    const double along = q.x * axis.x + q.y * axis.y + q.z * axis.z;
    const glm::dquat twist(q.w, along * axis.x, along * axis.y, along * axis.z);
    const double norm = std::sqrt(q.w * q.w + along * along);
    // q perpendicular to the axis (a 180-degree swing) leaves nothing to normalise.
    if (!(norm > 1e-12)) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    return twist * (1.0 / norm);
}

double twistDegrees(const Character& character, std::span<const glm::dvec3> axes, const Pose& pose,
                    int joint) {
    const int joints = character.skeleton.jointCount();
    SKIN_ASSERT(pose.jointCount() == joints && character.bindPose.jointCount() == joints &&
                    axes.size() == std::size_t(joints),
                "core::twistDegrees(): pose, bind pose, axes and skeleton differ in joint count");
    SKIN_ASSERT(joint >= 0 && joint < joints, "core::twistDegrees(): joint out of range");
    const glm::dquat d = internal::relativeLocalRotation(character.skeleton.parents(),
                                                         character.bindPose, pose, joint);
    return internal::twistAngleDegrees(d, axes[std::size_t(joint)]);
}

void twistDegrees(const Character& character, std::span<const glm::dvec3> axes, const Pose& pose,
                  std::span<double> out) {
    SKIN_ASSERT(out.size() == std::size_t(character.skeleton.jointCount()),
                "core::twistDegrees(): out differs from the joint count");
    for (std::size_t j = 0; j < out.size(); ++j)
        out[j] = twistDegrees(character, axes, pose, int(j));
}

}  // namespace core
