// Interpolation curves of one joint and the suspicious places among its rotation keys.
// Slerp: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985; nlerp and
// the sign ("antipodal") problem of quaternion keys: J. Blow, "Understanding slerp, then not
// using it", Game Developer, 2004.
#include "core/analysis/joint_curves.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/assert.h"
#include "core/internal/clip_evaluation.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr int kMinSamples = 200;
constexpr int kMaxSamples = 20000;

// The rotation angle of q relative to `rest`, shortest arc, degrees in [0, 180].
double angleFrom(const glm::dquat& rest, const glm::dquat& q) {
    const double d = std::abs(glm::dot(glm::normalize(rest), glm::normalize(q)));
    return 2.0 * std::acos(std::min(d, 1.0)) * kDegrees;
}

// The shortest-arc angle between two keys, degrees in [0, 180] (the same as angleFrom).
double arcDegrees(const glm::dquat& a, const glm::dquat& b) {
    return angleFrom(a, b);
}

// The node's rotation keys as stored (CubicSpline: the values between the tangents).
std::vector<CurveKey> rotationKeysOf(const ClipNode& node) {
    const Channel<glm::dquat>& c = node.rotation;
    const size_t per = c.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
    const size_t off = per == 3 ? 1 : 0;
    std::vector<CurveKey> keys(c.times.size());
    for (size_t k = 0; k < keys.size(); ++k) {
        keys[k].time = c.times[k];
        keys[k].rotation = c.values[per * k + off];
        keys[k].angleDegrees = angleFrom(node.rest.rotation, keys[k].rotation);
    }
    return keys;
}

// The sample times: every segment between 0, the rotation keys and the end gets the same
// number m of evenly spaced samples, m a multiple of samplesPerKey (so the sample at
// s / samplesPerKey of every key interval exists), at least kMinSamples in all where the cap
// allows, at most kMaxSamples; then the end itself.
std::vector<double> sampleTimes(const std::vector<CurveKey>& keys, double end, int samplesPerKey) {
    std::vector<double> cuts{0.0};
    for (const CurveKey& k : keys)
        if (k.time > cuts.back() && k.time < end) cuts.push_back(k.time);
    if (end > cuts.back()) cuts.push_back(end);
    const int segments = std::max(1, int(cuts.size()) - 1);
    const int spk = std::max(1, samplesPerKey);
    const int blocks = (kMinSamples + spk * segments - 1) / (spk * segments);
    const int m = std::clamp(blocks * spk, 1, std::max(1, (kMaxSamples - 1) / segments));
    std::vector<double> times;
    times.reserve(size_t(segments * m + 1));
    if (cuts.size() < 2) {  // a clip of no length: one sample
        times.push_back(0.0);
        return times;
    }
    for (size_t s = 0; s + 1 < cuts.size(); ++s)
        for (int i = 0; i < m; ++i)
            times.push_back(cuts[s] + (cuts[s + 1] - cuts[s]) * double(i) / double(m));
    times.push_back(end);
    return times;
}

// Slerp, nlerp and nearest between the rotation keys around t (held outside them).
void keyInterpolations(const std::vector<CurveKey>& keys, const glm::dquat& rest, CurveSample& s) {
    if (keys.empty()) return;  // all at the rest rotation: angle 0
    glm::dquat a = keys.front().rotation, sl = a, nl = a;
    if (s.time >= keys.back().time) {
        a = sl = nl = keys.back().rotation;
    } else if (s.time > keys.front().time) {
        const auto it = std::upper_bound(keys.begin(), keys.end(), s.time,
                                         [](double t, const CurveKey& k) { return t < k.time; });
        const CurveKey& k0 = *(it - 1);
        const double u = (s.time - k0.time) / (it->time - k0.time);
        a = k0.rotation;
        sl = slerpShortest(k0.rotation, it->rotation, u);
        nl = nlerpShortest(k0.rotation, it->rotation, u);
    }
    s.slerpAngle = angleFrom(rest, sl);
    s.nlerpAngle = angleFrom(rest, nl);
    s.nearestAngle = angleFrom(rest, a);
}

// Consecutive world orientations of `joint` with a negative dot product: the sign flips a
// seed file carries (its local keys are derived from them and from the parent's).
void seedSignFlips(std::span<const Pose> worldKeys, const Animation& clip, int joint,
                   std::vector<CurveMarker>& out) {
    for (size_t k = 0; k + 1 < worldKeys.size(); ++k) {
        const glm::dquat a = toDouble(worldKeys[k].orientations[size_t(joint)]);
        const glm::dquat b = toDouble(worldKeys[k + 1].orientations[size_t(joint)]);
        const double d = glm::dot(glm::normalize(a), glm::normalize(b));
        if (d < 0.0)
            out.push_back({CurveMarker::Kind::SignFlip, int(k), clip.keyTime(int(k)),
                           2.0 * std::acos(std::max(d, -1.0)) * kDegrees, 0.0});
    }
}

void channelSignFlips(const std::vector<CurveKey>& keys, std::vector<CurveMarker>& out) {
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        const double d =
            glm::dot(glm::normalize(keys[k].rotation), glm::normalize(keys[k + 1].rotation));
        if (d < 0.0)
            out.push_back({CurveMarker::Kind::SignFlip, int(k), keys[k].time,
                           2.0 * std::acos(std::max(d, -1.0)) * kDegrees, 0.0});
    }
}

void speedJumps(const std::vector<CurveKey>& keys, std::vector<CurveMarker>& out) {
    std::vector<double> speed;  // deg/s of interval k -> k + 1
    for (size_t k = 0; k + 1 < keys.size(); ++k)
        speed.push_back(arcDegrees(keys[k].rotation, keys[k + 1].rotation) /
                        (keys[k + 1].time - keys[k].time));
    for (size_t k = 1; k < speed.size(); ++k) {
        const double lo = std::min(speed[k - 1], speed[k]);
        const double hi = std::max(speed[k - 1], speed[k]);
        if (hi - lo > kSpeedJumpMinDegPerSec && hi > kSpeedJumpFactor * lo)
            out.push_back(
                {CurveMarker::Kind::SpeedJump, int(k), keys[k].time, speed[k], speed[k - 1]});
    }
}

std::vector<CurveMarker> markersOf(const Animation& clip, int joint,
                                   const std::vector<CurveKey>& keys,
                                   std::span<const Pose> worldKeys) {
    std::vector<CurveMarker> m;
    if (clip.isSeedGrid())
        seedSignFlips(worldKeys, clip, joint, m);
    else
        channelSignFlips(keys, m);
    speedJumps(keys, m);
    std::stable_sort(m.begin(), m.end(),
                     [](const CurveMarker& a, const CurveMarker& b) { return a.time < b.time; });
    return m;
}

std::vector<Pose> worldKeysOf(const Animation& clip) {
    return clip.isSeedGrid() ? clip.toRaw().keys : std::vector<Pose>{};
}

}  // namespace

JointCurves jointCurves(const Animation& clip, int joint, int samplesPerKey) {
    SKIN_ASSERT(joint >= 0 && joint < clip.jointCount(), "core::jointCurves(): joint out of range");
    SKIN_ASSERT(samplesPerKey >= 1, "core::jointCurves(): samplesPerKey must be >= 1");
    JointCurves c;
    c.joint = joint;
    c.node = clip.jointNodes()[size_t(joint)];
    const ClipNode& node = clip.nodes()[size_t(c.node)];
    c.rotationKeys = rotationKeysOf(node);
    const Channel<glm::dvec3>& tr = node.translation;
    const size_t per = tr.interpolation == ChannelInterpolation::CubicSpline ? 3 : 1;
    c.translationKeyTimes = tr.times;
    for (size_t k = 0; k < tr.times.size(); ++k)
        c.translationKeys.push_back(tr.values[per * k + (per == 3 ? 1 : 0)]);
    for (double t : sampleTimes(c.rotationKeys, clip.duration(false), samplesPerKey)) {
        CurveSample s;
        s.time = t;
        internal::EvaluationPoint at;
        at.time = t;
        const LocalTransform l = internal::evaluateNodeLocal(clip, at, c.node);
        s.clipRotation = l.rotation;
        s.translation = l.translation;
        s.clipAngle = angleFrom(node.rest.rotation, l.rotation);
        keyInterpolations(c.rotationKeys, node.rest.rotation, s);
        c.samples.push_back(s);
    }
    c.markers = markersOf(clip, joint, c.rotationKeys, worldKeysOf(clip));
    return c;
}

std::vector<std::string> curveWarnings(const Animation& clip, std::span<const std::string> names) {
    std::vector<std::string> lines;
    const std::vector<Pose> world = worldKeysOf(clip);  // once for all joints
    for (int j = 0; j < clip.jointCount(); ++j) {
        const ClipNode& node = clip.nodes()[size_t(clip.jointNodes()[size_t(j)])];
        const std::vector<CurveKey> keys = rotationKeysOf(node);
        const std::string name =
            size_t(j) < names.size() ? names[size_t(j)] : "joint " + std::to_string(j);
        for (const CurveMarker& m : markersOf(clip, j, keys, world)) {
            char buf[200];
            const double t = m.time;
            if (m.kind == CurveMarker::Kind::SignFlip)
                std::snprintf(buf, sizeof buf,
                              ": keys %d -> %d (%.3f s): quaternion sign flip (stored path "
                              "%.1f deg)",
                              m.key, m.key + 1, t, m.value);
            else
                std::snprintf(buf, sizeof buf,
                              ": keys %d -> %d (%.3f s): angular speed jumps from %.1f to %.1f "
                              "deg/s",
                              m.key, m.key + 1, t, m.previous, m.value);
            lines.push_back(name + buf);
        }
    }
    return lines;
}

}  // namespace core
