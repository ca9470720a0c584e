// Session: pose mode, the rotations typed by hand on top of the sampled pose
// (core/pose_edit.h), and the posed skeleton as a one-key clip for export.
#include <cmath>

#include "core/pose_edit.h"
#include "ui/session.h"

namespace ui {

glm::vec3 Session::jointEdit(int joint) const {
    if (joint < 0 || joint >= static_cast<int>(m_jointEdits.size())) return glm::vec3(0.0f);
    return m_jointEdits[static_cast<size_t>(joint)];
}

bool Session::hasPoseEdits() const {
    return editedJointCount() > 0;
}

int Session::editedJointCount() const {
    int count = 0;
    for (const glm::vec3& edit : m_jointEdits) count += core::isNoEdit(edit) ? 0 : 1;
    return count;
}

void Session::setJointEdit(int joint, const glm::vec3& degrees) {
    if (!character() || joint < 0 || joint >= character()->skeleton.jointCount()) return;
    if (!std::isfinite(degrees.x) || !std::isfinite(degrees.y) || !std::isfinite(degrees.z)) return;
    if (jointEdit(joint) == degrees) return;
    if (m_jointEdits.empty())
        m_jointEdits.assign(static_cast<size_t>(character()->skeleton.jointCount()),
                            glm::vec3(0.0f));
    m_jointEdits[static_cast<size_t>(joint)] = degrees;
    if (!hasPoseEdits()) m_jointEdits.clear();
    updatePose();
    emit poseEditsChanged();
}

void Session::turnJoint(int joint, const glm::quat& worldRotation) {
    if (!character() || joint < 0 || joint >= m_pose.jointCount()) return;
    setJointEdit(joint,
                 core::editAfterWorldRotation(m_pose.orientations[static_cast<size_t>(joint)],
                                              jointEdit(joint), worldRotation));
}

void Session::resetAllEdits() {
    if (m_jointEdits.empty()) return;
    m_jointEdits.clear();
    updatePose();
    emit poseEditsChanged();
}

void Session::setPoseOnBind(bool onBind) {
    if (onBind == m_poseOnBind) return;
    m_poseOnBind = onBind;
    updatePose();
    emit poseOnBindChanged(onBind);
}

void Session::applyPoseEdits() {
    if (character() && !m_jointEdits.empty())
        core::applyJointEdits(character()->skeleton, m_jointEdits, m_pose, m_editScratch);
}

std::shared_ptr<const core::Animation> Session::poseAsClip(const std::string& name) const {
    if (!character()) return nullptr;
    core::RawAnimation raw;
    raw.name = name;
    raw.keys.push_back(m_pose);
    core::Report report;
    auto clip = core::buildAnimation(std::move(raw), character()->skeleton.parents(), report);
    // The pose came from a built clip or bind pose and unit rotations: it always builds.
    if (!clip) return nullptr;
    return std::make_shared<const core::Animation>(std::move(*clip));
}

}  // namespace ui
