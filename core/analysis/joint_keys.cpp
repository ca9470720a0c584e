// jointKeys (joint_keys.h): the union of a node's channel key times, each marked with
// whether any channel keyed there moves.
#include "core/analysis/joint_keys.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace core {

namespace {

bool differs(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::length(a - b) > kKeyHoldDistance;
}

bool differs(const glm::dquat& a, const glm::dquat& b) {
    return 1.0 - std::abs(glm::dot(a, b)) > kKeyHoldRotation;
}

// The value of key k (cubic spline keys hold in-tangent, value, out-tangent).
template <class V>
const V& keyValue(const Channel<V>& channel, size_t k) {
    return channel.interpolation == ChannelInterpolation::CubicSpline ? channel.values[3 * k + 1]
                                                                      : channel.values[k];
}

template <class V>
void addChannel(const Channel<V>& channel, std::vector<JointKey>& keys) {
    for (size_t k = 0; k < channel.times.size(); ++k) {
        const bool changes = k == 0 || differs(keyValue(channel, k), keyValue(channel, k - 1));
        keys.push_back({channel.times[k], changes});
    }
}

}  // namespace

std::vector<JointKey> jointKeys(const Animation& animation, int joint) {
    std::vector<JointKey> keys;
    if (joint < 0 || joint >= animation.jointCount()) return keys;
    const ClipNode& node =
        animation.nodes()[static_cast<size_t>(animation.jointNodes()[static_cast<size_t>(joint)])];
    addChannel(node.translation, keys);
    addChannel(node.rotation, keys);
    addChannel(node.scale, keys);
    std::stable_sort(keys.begin(), keys.end(),
                     [](const JointKey& a, const JointKey& b) { return a.time < b.time; });
    // One entry per time: it changes when any channel keyed there does.
    std::vector<JointKey> merged;
    for (const JointKey& key : keys) {
        if (!merged.empty() && merged.back().time == key.time)
            merged.back().changes = merged.back().changes || key.changes;
        else
            merged.push_back(key);
    }
    return merged;
}

}  // namespace core
