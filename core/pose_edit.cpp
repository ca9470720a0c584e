// Pose mode edits (pose_edit.h): each edited joint's world rotation about its own position,
// carried down its subtree.
#include "core/pose_edit.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"

namespace core {

glm::quat eulerEditRotation(const glm::vec3& degrees) {
    const glm::vec3 radians = glm::radians(degrees);
    const glm::quat rx = glm::angleAxis(radians.x, glm::vec3(1.0f, 0.0f, 0.0f));
    const glm::quat ry = glm::angleAxis(radians.y, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::quat rz = glm::angleAxis(radians.z, glm::vec3(0.0f, 0.0f, 1.0f));
    return glm::normalize(rx * ry * rz);
}

glm::vec3 eulerEditDegrees(const glm::quat& rotation) {
    // R = Rx(a) Ry(b) Rz(c): row 0 is (cb cc, -cb sc, sb), row 1 ends in -sa cb, row 2 in
    // ca cb. glm matrices are column-major: m[column][row].
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(glm::dquat(rotation)));
    const double sinB = std::clamp(m[2][0], -1.0, 1.0);
    double a, b = std::asin(sinB), c;
    if (std::abs(sinB) < 1.0 - 1e-12) {
        a = std::atan2(-m[2][1], m[2][2]);
        c = std::atan2(-m[1][0], m[0][0]);
    } else {  // gimbal lock: only a + c (or c - a) is defined; give it all to c
        a = 0.0;
        c = std::atan2(m[0][1], m[1][1]);
    }
    return glm::vec3(glm::degrees(glm::dvec3(a, b, c)));
}

glm::vec3 editAfterWorldRotation(const glm::quat& orientation, const glm::vec3& degrees,
                                 const glm::quat& worldRotation) {
    // orientation = base * r(degrees); the new one is worldRotation * orientation, so the
    // new edit is base^-1 * worldRotation * orientation.
    const glm::dquat edit(eulerEditRotation(degrees));
    const glm::dquat current = glm::normalize(glm::dquat(orientation));
    const glm::dquat base = current * glm::inverse(edit);
    const glm::dquat next = glm::inverse(base) * glm::dquat(worldRotation) * current;
    return eulerEditDegrees(glm::quat(glm::normalize(next)));
}

void applyJointEdits(const Skeleton& skeleton, std::span<const glm::vec3> degrees, Pose& pose) {
    JointEditScratch scratch;
    applyJointEdits(skeleton, degrees, pose, scratch);
}

void applyJointEdits(const Skeleton& skeleton, std::span<const glm::vec3> degrees, Pose& pose,
                     JointEditScratch& scratch) {
    const int count = skeleton.jointCount();
    SKIN_ASSERT(pose.jointCount() == count, "the pose has the skeleton's joint count");
    if (degrees.empty()) return;
    SKIN_ASSERT(static_cast<int>(degrees.size()) == count, "one edit per joint");

    // Per moved joint, the rigid world motion it underwent: x -> position' + turn (x - pivot),
    // where pivot is its position before the edits. A child of a moved joint rides on its
    // parent's motion, then adds its own edit.
    const auto n = static_cast<size_t>(count);
    std::vector<glm::quat>& turn = scratch.turn;
    std::vector<glm::vec3>& pivot = scratch.pivot;
    std::vector<unsigned char>& moved = scratch.moved;
    turn.assign(n, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));  // no allocation once sized
    pivot.assign(n, glm::vec3(0.0f));
    moved.assign(n, 0);
    for (const int joint : skeleton.topologicalOrder()) {
        const auto j = static_cast<size_t>(joint);
        const int parent = skeleton.parent(joint);
        const bool carried = parent >= 0 && moved[static_cast<size_t>(parent)];
        const bool edited = !isNoEdit(degrees[j]);
        if (!carried && !edited) continue;
        pivot[j] = pose.positions[j];
        const glm::quat before = pose.orientations[j];
        if (carried) {
            const auto p = static_cast<size_t>(parent);
            pose.positions[j] = pose.positions[p] + turn[p] * (pivot[j] - pivot[p]);
            pose.orientations[j] = glm::normalize(turn[p] * before);
        }
        if (edited)
            pose.orientations[j] =
                glm::normalize(pose.orientations[j] * eulerEditRotation(degrees[j]));
        turn[j] = glm::normalize(pose.orientations[j] * glm::inverse(before));
        moved[j] = 1;
    }
}

}  // namespace core
