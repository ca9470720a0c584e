// Collapse (candy-wrapper) detection over a clip (see collapse_check.h). Why twist matters
// for linear blend only: L. Kavan, S. Collins, J. Zara, C. O'Sullivan, "Geometric skinning
// with approximate dual quaternion blending", ACM TOG 27(4), 2008, section 2.

#include "core/analysis/collapse_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/assert.h"
#include "core/internal/relative_rotation.h"

namespace core {

struct CollapseTracker::State {
    std::vector<int> parents;
    Pose bindPose;
    std::vector<glm::dvec3> axes;
    VolumeMeter meter;
    bool twistFindings = false;
    // Per joint, the worst finding so far (joint -1: none yet).
    std::vector<CollapseFinding> worstTwist;
    std::vector<CollapseFinding> worstVolume;
    // The last add()'s figures (per joint, per zone), reused between calls.
    std::vector<double> twist;
    std::vector<double> moved;  // degrees the local rotation moved from the bind pose
    std::vector<double> volumeLoss;
    std::vector<double> zoneLoss;

    int jointCount() const { return int(parents.size()); }
    void measureJoints(const Pose& pose);
    void measureZones(double time, std::span<const glm::vec3> deformed);
    void keepTwists(double time);
};

void CollapseTracker::State::measureJoints(const Pose& pose) {
    for (int j = 0; j < jointCount(); ++j) {
        const glm::dquat d = internal::relativeLocalRotation(parents, bindPose, pose, j);
        twist[std::size_t(j)] = internal::twistAngleDegrees(d, axes[std::size_t(j)]);
        moved[std::size_t(j)] = internal::rotationAngleDegrees(d);
    }
}

void CollapseTracker::State::measureZones(double time, std::span<const glm::vec3> deformed) {
    meter.measureZones(deformed, zoneLoss);
    std::fill(volumeLoss.begin(), volumeLoss.end(), 0.0);
    const std::span<const BlendZone> zones = meter.zones();
    for (std::size_t z = 0; z < zones.size(); ++z) {
        // The zone is named after the joint that moved further from the bind pose; on a
        // tie, the later joint (in a chain, the child).
        const BlendZone& zone = zones[z];
        if (!zone.band) continue;  // cups and strips: no collapse figure (volume_change.h)
        const bool toA = moved[std::size_t(zone.jointA)] > moved[std::size_t(zone.jointB)];
        const int joint = toA ? zone.jointA : zone.jointB;
        const int other = toA ? zone.jointB : zone.jointA;
        const double loss = zoneLoss[z];
        double& last = volumeLoss[std::size_t(joint)];
        last = std::max(last, loss);
        CollapseFinding& worst = worstVolume[std::size_t(joint)];
        if (loss > kCollapseVolumeLoss && (worst.joint < 0 || loss > worst.volumeLoss))
            worst = {joint, CollapseKind::Volume, time, twist[std::size_t(joint)], loss, other};
    }
}

void CollapseTracker::State::keepTwists(double time) {
    if (!twistFindings) return;
    for (int j = 0; j < jointCount(); ++j) {
        const double t = twist[std::size_t(j)];
        CollapseFinding& worst = worstTwist[std::size_t(j)];
        if (std::abs(t) > kCollapseTwistDegrees &&
            (worst.joint < 0 || std::abs(t) > std::abs(worst.twistDegrees)))
            worst = {j, CollapseKind::Twist, time, t, 0.0, -1};
    }
}

CollapseTracker::CollapseTracker(const Character& character, const MethodModule& method)
    : m_state(std::make_shared<State>()) {
    State& s = *m_state;
    s.parents.assign(character.skeleton.parents().begin(), character.skeleton.parents().end());
    s.bindPose = character.bindPose;
    s.axes = boneAxes(character);
    s.meter = VolumeMeter(character);
    s.twistFindings = method.family == SkinningMethod::LinearBlend;
    const std::size_t joints = s.parents.size();
    s.worstTwist.assign(joints, CollapseFinding{});
    s.worstVolume.assign(joints, CollapseFinding{});
    s.twist.assign(joints, 0.0);
    s.moved.assign(joints, 0.0);
    s.volumeLoss.assign(joints, 0.0);
    s.zoneLoss.assign(s.meter.zones().size(), 0.0);
}

void CollapseTracker::add(double time, const Pose& pose, std::span<const glm::vec3> deformed) {
    State& s = *m_state;
    SKIN_ASSERT(pose.jointCount() == s.jointCount(),
                "core::CollapseTracker::add(): the pose differs from the joint count");
    SKIN_ASSERT(deformed.size() == std::size_t(s.meter.vertexCount()),
                "core::CollapseTracker::add(): deformed differs from the vertex count");
    s.measureJoints(pose);
    s.measureZones(time, deformed);
    s.keepTwists(time);
}

std::vector<CollapseFinding> CollapseTracker::findings() const {
    std::vector<CollapseFinding> out;
    for (int j = 0; j < m_state->jointCount(); ++j) {
        if (m_state->worstTwist[std::size_t(j)].joint >= 0)
            out.push_back(m_state->worstTwist[std::size_t(j)]);
        if (m_state->worstVolume[std::size_t(j)].joint >= 0)
            out.push_back(m_state->worstVolume[std::size_t(j)]);
    }
    return out;
}

std::span<const double> CollapseTracker::lastTwist() const {
    return m_state->twist;
}

std::span<const double> CollapseTracker::lastVolumeLoss() const {
    return m_state->volumeLoss;
}

namespace {

std::string jointName(const Character& character, int joint) {
    if (joint >= 0 && joint < character.skeleton.jointCount())
        return character.skeleton.name(joint);
    return "joint " + std::to_string(joint);
}

}  // namespace

std::string formatFinding(const Character& character, const CollapseFinding& finding) {
    char text[160];
    if (finding.kind == CollapseKind::Twist)
        std::snprintf(text, sizeof text,
                      ": twist %.1f deg at %.3f s exceeds %.0f deg (linear blend collapses)",
                      finding.twistDegrees, finding.time, kCollapseTwistDegrees);
    else if (finding.volumeLoss > 1.0)  // the band was pushed through itself (volume_change.h)
        std::snprintf(text, sizeof text,
                      " collapses through itself at %.3f s (volume %.1f %% of its bind volume)",
                      finding.time, 100.0 * (1.0 - finding.volumeLoss));
    else
        std::snprintf(text, sizeof text, " loses %.1f %% volume at %.3f s (> %.0f %%)",
                      100.0 * finding.volumeLoss, finding.time, 100.0 * kCollapseVolumeLoss);
    if (finding.kind == CollapseKind::Twist) return jointName(character, finding.joint) + text;
    return jointName(character, finding.joint) + ": blend zone with " +
           jointName(character, finding.otherJoint) + text;
}

}  // namespace core
