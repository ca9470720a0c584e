// Forward kinematics over the rig: world_q = parent_q * local_q, world_p = parent_p +
// parent_q * (bind_p - bind_parent_p), evaluated in double and rounded once at the end.
#include "animation_rig.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace chargen {

LocalPose::LocalPose() : rotation(static_cast<size_t>(kJointCount), glm::dquat(1, 0, 0, 0)) {}

glm::dquat& LocalPose::operator[](const char* joint) {
    return rotation[static_cast<size_t>(rig().find(joint))];
}

void LocalPose::apply(const char* joint, const glm::dquat& q) {
    glm::dquat& r = (*this)[joint];
    r = r * q;
}

glm::dquat rot(const glm::dvec3& axis, double degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

WorldPose forwardKinematics(const LocalPose& pose) {
    const Rig& r = rig();
    WorldPose w;
    w.positions.resize(static_cast<size_t>(r.jointCount()));
    w.orientations.resize(static_cast<size_t>(r.jointCount()));
    // The tables list every parent before its children.
    for (int j = 0; j < r.jointCount(); ++j) {
        const size_t i = static_cast<size_t>(j);
        const int p = r.parents[i];
        if (p < 0) {
            w.positions[i] = r.bindPositions[i] + pose.rootOffset;
            w.orientations[i] = pose.rotation[i];
        } else {
            const size_t pi = static_cast<size_t>(p);
            w.orientations[i] = glm::normalize(w.orientations[pi] * pose.rotation[i]);
            w.positions[i] =
                w.positions[pi] + w.orientations[pi] * (r.bindPositions[i] - r.bindPositions[pi]);
        }
    }
    return w;
}

void plantFeet(LocalPose& pose) {
    const Rig& r = rig();
    const WorldPose w = forwardKinematics(pose);
    double lowest = 1e9;
    for (const char* name : {"foot_l", "foot_r", "toe_l", "toe_r"}) {
        const size_t j = static_cast<size_t>(r.find(name));
        lowest = std::min(lowest, w.positions[j].y - r.bindPositions[j].y);
    }
    pose.rootOffset.y -= lowest;
}

core::RawAnimation toRawAnimation(const std::string& name, const std::vector<WorldPose>& keys) {
    core::RawAnimation raw;
    raw.name = name;
    raw.keyRate = core::kDefaultKeyRate;
    std::vector<glm::dquat> previous;
    for (const WorldPose& w : keys) {
        const bool first = previous.empty();
        previous.resize(w.orientations.size());
        core::Pose pose(static_cast<int>(w.positions.size()));
        for (size_t j = 0; j < w.positions.size(); ++j) {
            glm::dquat q = glm::normalize(w.orientations[j]);
            // First key: w >= 0; later keys: the hemisphere of the key before.
            if (first ? q.w < 0.0 : glm::dot(previous[j], q) < 0.0) q = -q;
            pose.positions[j] = glm::vec3(w.positions[j]);
            pose.orientations[j] = glm::quat(static_cast<float>(q.w), static_cast<float>(q.x),
                                             static_cast<float>(q.y), static_cast<float>(q.z));
            previous[j] = q;
        }
        raw.keys.push_back(std::move(pose));
    }
    return raw;
}

double curve(double t, const std::vector<Key>& keys) {
    if (t <= keys.front().t) return keys.front().v;
    for (size_t i = 1; i < keys.size(); ++i) {
        if (t <= keys[i].t) {
            const double u = (t - keys[i - 1].t) / (keys[i].t - keys[i - 1].t);
            const double s = u * u * (3.0 - 2.0 * u);
            return keys[i - 1].v + (keys[i].v - keys[i - 1].v) * s;
        }
    }
    return keys.back().v;
}

}  // namespace chargen
