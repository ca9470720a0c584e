// Animation building: validation of channels and world keys, the seed conversion to local
// channels, key times.
#include "core/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/assert.h"
#include "core/internal/utf8.h"
#include "core/quaternion.h"
#include "core/sampling.h"

namespace core {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x + v.y + v.z);
}
bool finite(const glm::dquat& q) {
    return std::isfinite(q.x + q.y + q.z + q.w);
}

std::string where(int frame, size_t joint) {
    return "frame " + std::to_string(frame) + ", joint " + std::to_string(joint) + ": ";
}

// Checks one world key; normalises its quaternions in place, counting them in `normalised`.
bool checkKey(Pose& key, int frame, int jointCount, int& normalised, Report& report,
              const std::string& file) {
    if (key.jointCount() != jointCount ||
        key.orientations.size() != static_cast<size_t>(jointCount)) {
        report.error(file, 0,
                     "frame " + std::to_string(frame) + ": " +
                         std::to_string(key.positions.size()) + " positions and " +
                         std::to_string(key.orientations.size()) + " orientations, expected " +
                         std::to_string(jointCount));
        return false;
    }
    for (size_t j = 0; j < key.positions.size(); ++j) {
        glm::quat& q = key.orientations[j];
        if (!finite(key.positions[j]) || !finite(q)) {
            report.error(file, 0, where(frame, j) + "position or orientation is not finite");
            return false;
        }
        // Length in double: the unit test must not depend on float rounding of the sum.
        const double len = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z +
                                     double(q.w) * q.w);
        if (len == 0.0) {
            report.error(file, 0, where(frame, j) + "zero quaternion");
            return false;
        }
        if (std::fabs(len - 1.0) > kUnitTolerance) {
            q = glm::quat(float(q.w / len), float(q.x / len), float(q.y / len), float(q.z / len));
            ++normalised;
        }
    }
    return true;
}

// Counts of what channel validation changed, for one warning each.
struct ChannelFixes {
    int normalisedRotations = 0;
    int zeroScales = 0;
    std::string firstZeroScale;
};

std::string channelWhere(const std::string& clip, size_t node, const ClipNode& n,
                         const char* component) {
    return "clip '" + clip + "', node " + std::to_string(node) +
           (n.name.empty() ? "" : " '" + n.name + "'") + ", " + component + ": ";
}

template <class V>
bool checkTimes(const Channel<V>& c, const std::string& at, Report& report,
                const std::string& file) {
    const size_t per = c.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
    if (c.values.size() != c.times.size() * per) {
        report.error(file, 0,
                     at + std::to_string(c.times.size()) + " key times and " +
                         std::to_string(c.values.size()) + " values (expected " +
                         std::to_string(c.times.size() * per) + ")");
        return false;
    }
    for (size_t k = 0; k < c.times.size(); ++k) {
        const double t = c.times[k];
        if (!std::isfinite(t) || t < 0.0 || (k > 0 && !(t > c.times[k - 1]))) {
            char text[96];
            std::snprintf(text, sizeof text,
                          "key %zu: time %.9g is not finite, >= 0 and increasing", k, t);
            report.error(file, 0, at + text);
            return false;
        }
    }
    for (size_t k = 0; k < c.values.size(); ++k)
        if (!finite(c.values[k])) {
            report.error(file, 0, at + "key " + std::to_string(k / per) + ": value is not finite");
            return false;
        }
    return true;
}

bool checkRotations(Channel<glm::dquat>& c, const std::string& at, ChannelFixes& fixes,
                    Report& report, const std::string& file) {
    const size_t per = c.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
    for (size_t k = 0; k < c.values.size(); ++k) {
        if (per == 3 && k % 3 != 1) continue;  // tangents are not rotations
        glm::dquat& q = c.values[k];
        const double len = glm::length(q);
        if (len < 1e-12) {
            report.error(file, 0, at + "key " + std::to_string(k / per) + ": zero rotation");
            return false;
        }
        if (std::abs(len - 1.0) > kUnitTolerance) {
            q /= len;
            ++fixes.normalisedRotations;
        }
    }
    return true;
}

bool checkNode(ClipNode& n, size_t index, const std::string& clip, ChannelFixes& fixes,
               Report& report, const std::string& file) {
    const std::string at = channelWhere(clip, index, n, "node");
    if (n.parent < -1 || n.parent >= static_cast<int>(index)) {
        report.error(file, 0,
                     at + "parent " + std::to_string(n.parent) + " is not an earlier node");
        return false;
    }
    if (!finite(n.rest.translation) || !finite(n.rest.rotation) || !finite(n.rest.scale) ||
        glm::length(n.rest.rotation) < 1e-12) {
        report.error(file, 0, at + "rest transform is not finite or has a zero rotation");
        return false;
    }
    // Left as is when unit to double precision already: normalising a normalised quaternion
    // can move it by an ulp, and buildClip(clip.toRawClip()) must give the clip back bit for
    // bit (the import worker's archive rebuilds clips this way).
    if (std::abs(glm::length(n.rest.rotation) - 1.0) > 1e-14)
        n.rest.rotation = glm::normalize(n.rest.rotation);
    if (!checkTimes(n.translation, channelWhere(clip, index, n, "translation"), report, file) ||
        !checkTimes(n.rotation, channelWhere(clip, index, n, "rotation"), report, file) ||
        !checkTimes(n.scale, channelWhere(clip, index, n, "scale"), report, file) ||
        !checkRotations(n.rotation, channelWhere(clip, index, n, "rotation"), fixes, report, file))
        return false;
    const size_t per = n.scale.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
    for (size_t k = 0; k < n.scale.values.size(); ++k) {
        if (per == 3 && k % 3 != 1) continue;  // a tangent of 0 is a flat curve, not a scale
        const glm::dvec3& s = n.scale.values[k];
        if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) {
            if (fixes.zeroScales++ == 0)
                fixes.firstZeroScale = n.name.empty() ? std::to_string(index) : n.name;
        }
    }
    return true;
}

bool differsFromOne(const glm::dvec3& s) {
    return std::abs(s.x - 1.0) > 1e-6 || std::abs(s.y - 1.0) > 1e-6 || std::abs(s.z - 1.0) > 1e-6;
}

bool anyScale(const std::vector<ClipNode>& nodes) {
    for (const ClipNode& n : nodes) {
        if (differsFromOne(n.rest.scale) && n.scale.empty()) return true;
        const size_t per = n.scale.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
        for (size_t k = 0; k < n.scale.values.size(); ++k)
            if ((per == 1 || k % 3 == 1) && differsFromOne(n.scale.values[k])) return true;
    }
    return false;
}

// The distinct key times of every channel, sorted. Times closer than 1e-9 s count as one.
std::vector<double> unionOfKeyTimes(const std::vector<ClipNode>& nodes) {
    std::vector<double> t;
    for (const ClipNode& n : nodes)
        for (const auto* c : {&n.translation.times, &n.rotation.times, &n.scale.times})
            t.insert(t.end(), c->begin(), c->end());
    t.push_back(0.0);
    std::sort(t.begin(), t.end());
    std::vector<double> out;
    for (double x : t)
        if (out.empty() || x - out.back() > 1e-9) out.push_back(x);
    return out;
}

}  // namespace

std::optional<Animation> buildClip(RawClip raw, Report& report, const std::string& file) {
    internal::sanitizeName(raw.name, "clip '" + internal::replaceInvalidUtf8(raw.name) + "'",
                           report, file);
    for (size_t i = 0; i < raw.nodes.size(); ++i)
        internal::sanitizeName(raw.nodes[i].name,
                               "clip '" + raw.name + "', node " + std::to_string(i), report, file);
    const std::string at = "clip '" + raw.name + "': ";
    if (raw.nodes.empty() || raw.jointNodes.empty()) {
        report.error(file, 0, at + "no node or no joint");
        return std::nullopt;
    }
    ChannelFixes fixes;
    for (size_t i = 0; i < raw.nodes.size(); ++i)
        if (!checkNode(raw.nodes[i], i, raw.name, fixes, report, file)) return std::nullopt;
    for (size_t j = 0; j < raw.jointNodes.size(); ++j)
        if (raw.jointNodes[j] < 0 || raw.jointNodes[j] >= static_cast<int>(raw.nodes.size())) {
            report.error(file, 0,
                         at + "joint " + std::to_string(j) + " names node " +
                             std::to_string(raw.jointNodes[j]) + ", which is not in the clip");
            return std::nullopt;
        }
    std::vector<double> keys = unionOfKeyTimes(raw.nodes);
    if (!std::isfinite(raw.duration) || raw.duration < 0.0 || raw.duration + 1e-9 < keys.back()) {
        char text[128];
        std::snprintf(text, sizeof text,
                      "duration %.9g s is not finite or ends before the last key (%.9g s)",
                      raw.duration, keys.back());
        report.error(file, 0, at + text);
        return std::nullopt;
    }
    if (!std::isfinite(raw.keyRate) || raw.keyRate < 0.0f) {
        report.error(file, 0,
                     at + "key rate " + std::to_string(raw.keyRate) + " is not finite and >= 0");
        return std::nullopt;
    }
    if (fixes.normalisedRotations > 0)
        report.warning(file, 0,
                       at + std::to_string(fixes.normalisedRotations) +
                           " non-unit rotation keys were normalised");
    if (fixes.zeroScales > 0)
        report.warning(
            file, 0,
            at + std::to_string(fixes.zeroScales) +
                " scale keys have a zero component (the joint collapses); first on node '" +
                fixes.firstZeroScale + "'");
    Animation a;
    a.m_name = std::move(raw.name);
    a.m_duration = std::max(raw.duration, keys.back());
    a.m_loopDuration = a.m_duration;
    a.m_ticksPerSecond = raw.ticksPerSecond;
    a.m_hasScale = anyScale(raw.nodes);
    a.m_keyRate = raw.keyRate;
    if (a.m_keyRate <= 0.0f) {  // from the keys: their count over the duration
        a.m_keyRate = a.m_duration > 0.0 ? float((double(keys.size()) - 1.0) / a.m_duration)
                                         : kDefaultKeyRate;
        if (!(a.m_keyRate > 0.0f)) a.m_keyRate = kDefaultKeyRate;
    }
    a.m_nodes = std::move(raw.nodes);
    a.m_jointNodes = std::move(raw.jointNodes);
    a.m_keyTimes = std::move(keys);
    return a;
}

namespace {

// Joints ordered parents first (a depth-first walk from the roots, in index order). Parents
// that would form a cycle or are out of range were rejected by the caller.
std::vector<int> parentsFirst(std::span<const int> parents, int jointCount) {
    std::vector<std::vector<int>> children(static_cast<size_t>(jointCount));
    std::vector<int> order, stack;
    for (int j = jointCount - 1; j >= 0; --j) {
        const int p = parents.empty() ? -1 : parents[static_cast<size_t>(j)];
        if (p < 0)
            stack.push_back(j);
        else
            children[static_cast<size_t>(p)].push_back(j);
    }
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        order.push_back(j);
        const auto& c = children[static_cast<size_t>(j)];
        for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
    }
    return order;
}

glm::dquat toD(const glm::quat& q) {
    return glm::dquat(q.w, q.x, q.y, q.z);
}

// inverse(world(parent)) * world(j) for rigid world transforms, in double. The parent's
// orientation is normalised for the rotation of positions (as forward kinematics does) and
// inverted exactly for the orientation, so parent * local gives the file's value back.
LocalTransform localOf(const Pose& key, int joint, int parent) {
    const glm::dvec3 p(key.positions[size_t(joint)]);
    const glm::dquat q = toD(key.orientations[size_t(joint)]);
    if (parent < 0) return {p, q, glm::dvec3(1.0)};
    const glm::dvec3 pp(key.positions[size_t(parent)]);
    const glm::dquat qp = toD(key.orientations[size_t(parent)]);
    const glm::dquat unit = glm::normalize(qp);
    return {glm::conjugate(unit) * (p - pp), glm::inverse(qp) * q, glm::dvec3(1.0)};
}

}  // namespace

std::optional<Animation> buildAnimation(RawAnimation raw, std::span<const int> parents,
                                        Report& report, const std::string& file) {
    if (raw.keys.empty()) {
        report.error(file, 0, "animation has no key frame");
        return std::nullopt;
    }
    if (!std::isfinite(raw.keyRate) || raw.keyRate <= 0.0f) {
        report.error(file, 0,
                     "key rate " + std::to_string(raw.keyRate) + " must be a finite number > 0");
        return std::nullopt;
    }
    const int jointCount = raw.keys.front().jointCount();
    if (jointCount == 0) {
        report.error(file, 0, "animation has zero joints");
        return std::nullopt;
    }
    internal::sanitizeName(raw.name, "clip '" + internal::replaceInvalidUtf8(raw.name) + "'",
                           report, file);
    SKIN_ASSERT(parents.empty() || parents.size() == static_cast<size_t>(jointCount),
                "core::buildAnimation(): parents do not match the joint count");
    int normalised = 0;
    for (size_t k = 0; k < raw.keys.size(); ++k)
        if (!checkKey(raw.keys[k], static_cast<int>(k), jointCount, normalised, report, file))
            return std::nullopt;
    if (normalised > 0)
        report.warning(file, 0,
                       std::to_string(normalised) + " non-unit quaternions were normalised");
    const std::vector<int> order = parentsFirst(parents, jointCount);
    SKIN_ASSERT(order.size() == static_cast<size_t>(jointCount),
                "core::buildAnimation(): parents form a cycle");
    Animation a;
    a.m_name = std::move(raw.name);
    a.m_keyRate = raw.keyRate;
    a.m_ticksPerSecond = raw.keyRate;
    a.m_seedGrid = true;
    const size_t frames = raw.keys.size();
    a.m_keyTimes.resize(frames);
    for (size_t k = 0; k < frames; ++k) a.m_keyTimes[k] = double(k) / double(raw.keyRate);
    a.m_duration = double(frames - 1) / double(raw.keyRate);
    a.m_loopDuration = double(frames) / double(raw.keyRate);
    a.m_jointNodes.assign(static_cast<size_t>(jointCount), -1);
    a.m_nodes.resize(static_cast<size_t>(jointCount));
    for (size_t n = 0; n < order.size(); ++n) a.m_jointNodes[size_t(order[n])] = int(n);
    for (size_t n = 0; n < order.size(); ++n) {
        const int joint = order[n];
        const int parent = parents.empty() ? -1 : parents[size_t(joint)];
        ClipNode& node = a.m_nodes[n];
        node.parent = parent < 0 ? -1 : a.m_jointNodes[size_t(parent)];
        node.translation.times = a.m_keyTimes;
        node.rotation.times = a.m_keyTimes;
        node.translation.values.reserve(frames);
        node.rotation.values.reserve(frames);
        for (const Pose& key : raw.keys) {
            const LocalTransform local = localOf(key, joint, parent);
            node.translation.values.push_back(local.translation);
            node.rotation.values.push_back(local.rotation);
        }
        node.rest = {node.translation.values.front(), glm::normalize(node.rotation.values.front()),
                     glm::dvec3(1.0)};
    }
    return a;
}

double Animation::keyTime(int frame) const {
    SKIN_ASSERT(frame >= 0 && frame < frameCount(),
                "core::Animation::keyTime(): frame out of range");
    return m_keyTimes[static_cast<size_t>(frame)];
}

Pose Animation::key(int frame) const {
    Pose pose;
    sampleAtKey(*this, frame, pose);
    return pose;
}

RawClip Animation::toRawClip() const {
    return RawClip{m_name, m_duration, m_keyRate, m_ticksPerSecond, m_nodes, m_jointNodes};
}

RawAnimation Animation::toRaw() const {
    if (m_seedGrid) {
        RawAnimation raw{m_name, m_keyRate, {}};
        for (int k = 0; k < frameCount(); ++k) raw.keys.push_back(key(k));
        return raw;
    }
    return resampleToWorldKeys(*this, m_keyRate);
}

double resampledKeyCount(const Animation& animation, float rate) {
    // Frames up to and including the last key; a duration within 1e-6 of a frame ends on it.
    return std::ceil(animation.duration(false) * double(rate) - 1e-6) + 1.0;
}

RawAnimation resampleToWorldKeys(const Animation& animation, float rate) {
    SKIN_ASSERT(rate > 0.0f && std::isfinite(rate),
                "core::resampleToWorldKeys(): rate must be > 0");
    const double count = resampledKeyCount(animation, rate);
    SKIN_ASSERT(count <= kMaxResampledKeys,
                "core::resampleToWorldKeys(): too many keys (check resampledKeyCount() first)");
    RawAnimation raw{animation.name(), rate, {}};
    const double end = animation.duration(false);
    const long long frames = static_cast<long long>(count);
    raw.keys.reserve(static_cast<size_t>(frames));
    const SampleOptions once{false, Interpolation::Slerp, InterpolationSpace::Local};
    for (long long f = 0; f < frames; ++f) {
        Pose pose;
        sample(animation, std::min(double(f) / double(rate), end), once, pose);
        pose.scales.clear();  // the seed format has no scale
        raw.keys.push_back(std::move(pose));
    }
    return raw;
}

}  // namespace core
