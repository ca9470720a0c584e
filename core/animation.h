#pragma once
// An animation clip, as files and engines define one: per node of a hierarchy its local
// translation, rotation and scale channels, each with its own key times and interpolation
// (step, linear / slerp, or glTF's cubic spline), and the rest local transform of what a
// channel does not animate. Sampling a time evaluates the channels and walks the hierarchy
// (forward kinematics, sampling.h) to the world pose of every skeleton joint.
//
// Two raw forms build the immutable, move-only Animation:
//  - RawClip (importers): the channels as the file has them, on the file's own node
//    hierarchy (joints and the nodes between them), nothing resampled.
//  - RawAnimation (the seed ".animation" format): world poses on a uniform key grid. It is
//    converted to local channels with the skeleton's parents: joint j's local transform is
//    inverse(world(parent)) * world(j), one linear key per frame, so forward kinematics at
//    a key gives the file's world pose back (to double rounding).
//
// Keys and timing: the clip's keys are the union of its channels' key times (seconds, the
// first at 0). A seed clip has key k at k / keyRate, loops with period frameCount / keyRate
// (the last key blends back into the first) and plays once up to its last key
// (frameCount - 1) / keyRate. A file's clip loops and plays once over its own duration.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/pose.h"
#include "core/report.h"

namespace core {

inline constexpr float kDefaultKeyRate = 25.0f;  // key frames per second (the seed's FRAMERATE)

enum class ChannelInterpolation { Step, Linear, CubicSpline };

// One animated component of one node. `times` in seconds, finite and strictly increasing.
// `values` has one value per key, or for CubicSpline three (in-tangent, value, out-tangent,
// glTF 2.0 order; tangents in units per second). An empty channel is not animated.
template <class V>
struct Channel {
    ChannelInterpolation interpolation = ChannelInterpolation::Linear;
    std::vector<double> times;
    std::vector<V> values;
    bool empty() const { return times.empty(); }
    friend bool operator==(const Channel&, const Channel&) = default;
};

struct LocalTransform {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
    friend bool operator==(const LocalTransform&, const LocalTransform&) = default;
};

struct ClipNode {
    std::string name;     // the file's node name (may be empty: seed clips)
    int parent = -1;      // -1 for a root, else an earlier node (parents come first)
    LocalTransform rest;  // what each empty channel stands for
    Channel<glm::dvec3> translation;
    Channel<glm::dquat> rotation;
    Channel<glm::dvec3> scale;
};

struct RawClip {
    std::string name;
    double duration = 0.0;        // seconds; >= the last key time
    float keyRate = 0.0f;         // the file's key rate (timeline steps, export); 0: from the keys
    double ticksPerSecond = 0.0;  // as the file says (information only)
    std::vector<ClipNode> nodes;
    std::vector<int> jointNodes;  // per skeleton joint, the node that drives it
};

struct RawAnimation {
    std::string name;
    float keyRate = kDefaultKeyRate;  // key frames per second, > 0
    std::vector<Pose> keys;           // all with the same joint count; world poses
};

class Animation {
public:
    Animation() = default;
    Animation(const Animation&) = delete;
    Animation& operator=(const Animation&) = delete;
    Animation(Animation&&) noexcept = default;
    Animation& operator=(Animation&&) noexcept = default;

    const std::string& name() const { return m_name; }
    void setName(std::string name) { m_name = std::move(name); }
    // Key frames per second: the seed's key rate, or the file's (its keys' grid, else 30).
    float keyRate() const { return m_keyRate; }
    double ticksPerSecond() const { return m_ticksPerSecond; }
    // Number of keys: the distinct key times over all channels.
    int frameCount() const { return static_cast<int>(m_keyTimes.size()); }
    int jointCount() const { return static_cast<int>(m_jointNodes.size()); }
    std::span<const double> keyTimes() const { return m_keyTimes; }
    double keyTime(int frame) const;
    // The world pose at keyTime(frame) (forward kinematics, computed on each call).
    Pose key(int frame) const;
    // Seconds covered when looping or played once (see the header comment).
    double duration(bool looping) const { return looping ? m_loopDuration : m_duration; }
    // True for clips built from world poses on a uniform grid (the seed format).
    bool isSeedGrid() const { return m_seedGrid; }
    // True when any node has a rest or animated scale other than 1 (beyond 1e-6).
    bool hasScale() const { return m_hasScale; }
    std::span<const ClipNode> nodes() const { return m_nodes; }
    std::span<const int> jointNodes() const { return m_jointNodes; }
    // World poses at every key, at keyRate() (a seed clip gives back its own keys).
    RawAnimation toRaw() const;
    RawClip toRawClip() const;

private:
    friend std::optional<Animation> buildClip(RawClip, Report&, const std::string&);
    friend std::optional<Animation> buildAnimation(RawAnimation, std::span<const int>, Report&,
                                                   const std::string&);
    std::string m_name;
    float m_keyRate = kDefaultKeyRate;
    double m_ticksPerSecond = 0.0;
    double m_duration = 0.0;
    double m_loopDuration = 0.0;
    bool m_seedGrid = false;
    bool m_hasScale = false;
    std::vector<ClipNode> m_nodes;
    std::vector<int> m_jointNodes;
    std::vector<double> m_keyTimes;
};

// Validates and builds a clip from channels. Errors (nullopt), naming the clip, node and
// key: no node or joint, a parent that is not an earlier node, a joint node out of range, a
// channel whose times are not finite and strictly increasing or start below 0, a value
// count that does not match its times (x3 for CubicSpline), non-finite values, a zero
// rotation, a non-finite or non-positive duration shorter than the last key, a key rate
// that is negative or not finite. Warnings: non-unit rotation keys (normalised, one
// warning with the count), zero scale keys (the node collapses).
std::optional<Animation> buildClip(RawClip raw, Report& report, const std::string& file = {});

// Validates world keys (errors: no key, joint counts differing between keys, zero joints,
// non-finite or non-positive key rate, non-finite position or orientation, zero-length
// quaternion; quaternions further than kUnitTolerance from unit length are normalised, one
// warning with the count) and converts them to local channels with `parents` (one per
// joint, -1 for roots, a parent before or after its child; empty: every joint a root).
std::optional<Animation> buildAnimation(RawAnimation raw, std::span<const int> parents,
                                        Report& report, const std::string& file = {});
inline std::optional<Animation> buildAnimation(RawAnimation raw, Report& report,
                                               const std::string& file = {}) {
    return buildAnimation(std::move(raw), {}, report, file);
}

// World poses of `animation` sampled every 1 / rate seconds over its once duration (the
// last key included), with local interpolation: what a seed ".animation" holds. rate > 0,
// and resampledKeyCount(animation, rate) at most kMaxResampledKeys (asserted): the count
// comes from file data (durations, key rates) and user options, so callers check it first.
RawAnimation resampleToWorldKeys(const Animation& animation, float rate);
// The number of keys resampleToWorldKeys(animation, rate) makes, computed in double (it may
// be astronomically large, or not finite for a non-finite rate).
double resampledKeyCount(const Animation& animation, float rate);
inline constexpr double kMaxResampledKeys = 1e9;

}  // namespace core
