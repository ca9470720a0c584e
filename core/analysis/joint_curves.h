#pragma once
// The interpolation curves of one joint over a whole clip, for the Curves view and for
// `check`: the local rotation and translation of the joint's node at its keys (as the file
// stores them, signs included) and sampled densely between them with the clip's own
// interpolation, with slerp, with nlerp and with nearest (step); plus the places where the
// keys are suspicious:
//  - a sign flip: consecutive rotation keys whose quaternions have a negative dot product.
//    The two keys then describe the rotation through the long way round as stored
//    (2 acos(dot) > 180 degrees); slerp and the shortest-arc nlerp take the short way, a
//    component-wise lerp would not. Harmless to this inspector, a bug in many engines.
//    Only consecutive keys in stored order count (not a looping clip's last -> first key).
//  - an angular-speed jump: the angular speed (shortest-arc angle between consecutive keys
//    over their time step) changes between one key interval and the next by more than
//    kSpeedJumpFactor times and by more than kSpeedJumpMinDegPerSec: with speeds a (keys
//    k-1 -> k) and b (keys k -> k+1), max(a, b) > kSpeedJumpFactor * min(a, b) and
//    |b - a| > kSpeedJumpMinDegPerSec. A joint that starts from rest (a = 0) counts. The
//    thresholds leave alone the ordinary changes of pace of a gait (a knee slowing from
//    240 to 70 deg/s at heel strike) and catch a pop: a turn per second gained or lost
//    from one key to the next.
// Rotation keys are those of the node's rotation channel (its own times, its own indices:
// a file clip's channels need not share the clip's keys); a seed clip's are its key frames.
//
// Seed clips (Animation::isSeedGrid()): the file stores world orientations, and
// buildAnimation() derives local keys as conj(q_parent) q without changing any sign, so a
// local key flips when the joint's world key flips or its parent's does. Their rotation
// keys and curves are those derived local keys, but the SignFlip markers are the flips the
// file carries: consecutive WORLD keys of the joint itself (Animation::toRaw()) with a
// negative dot product (`value` then the stored world path's angle). A parent's flip is
// reported on the parent alone. Speed jumps use the local keys (sign-independent).
// Angles in degrees, times in seconds.

#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/animation.h"

namespace core {

inline constexpr double kSpeedJumpFactor = 4.0;
inline constexpr double kSpeedJumpMinDegPerSec = 360.0;

struct CurveKey {
    double time = 0.0;
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // as stored (not sign-canonicalised)
    double angleDegrees = 0.0;  // rotation angle of the key relative to the node's rest
                                // rotation, shortest arc, [0, 180]
};

struct CurveSample {
    double time = 0.0;
    // Local rotation angle (degrees, relative to the rest rotation, [0, 180]) by method.
    double clipAngle = 0.0;  // the channel's own interpolation (what Local playback shows)
    double slerpAngle = 0.0;
    double nlerpAngle = 0.0;
    double nearestAngle = 0.0;
    glm::dquat clipRotation{1.0, 0.0, 0.0, 0.0};  // for the per-component plot
    glm::dvec3 translation{0.0};                  // the clip's interpolated local translation
};

struct CurveMarker {
    enum class Kind { SignFlip, SpeedJump } kind = Kind::SignFlip;
    // The first key of the interval: SignFlip keys key and key + 1; SpeedJump the interval
    // key -> key + 1 whose speed differs from that of key - 1 -> key.
    int key = 0;
    double time = 0.0;      // the time of `key`
    double value = 0.0;     // SignFlip: the stored path's angle (> 180); SpeedJump: deg/s after
    double previous = 0.0;  // SpeedJump: deg/s before (interval key - 1 -> key); SignFlip: 0
};

struct JointCurves {
    int joint = -1;
    int node = -1;  // the clip node driving the joint
    std::vector<CurveKey> rotationKeys;
    std::vector<double> translationKeyTimes;
    std::vector<glm::dvec3> translationKeys;
    std::vector<CurveSample> samples;  // ascending times over [0, duration(false)]
    std::vector<CurveMarker> markers;  // ascending by time (stable: sign flips first)
};

// The curves of `joint` (0 <= joint < clip.jointCount(), asserted) with `samplesPerKey`
// (>= 1, asserted) samples per key interval of the rotation channel (at least 200 samples
// over the clip, at most 20000). The segments between 0, the rotation keys and the clip's
// end all get the same number m of evenly spaced samples, m a multiple of samplesPerKey
// (so the sample at i / samplesPerKey of every key interval exists, e.g. the mid-key for an
// even samplesPerKey), then one sample at the end. Slerp / nlerp / nearest interpolate the
// rotation keys around each time on the shortest arc (nearest: the key at or before it),
// holding the first and last key outside them; clipAngle and translation evaluate the
// channels at the time as Local playback does when played once. A node without rotation
// keys has all angles 0.
JointCurves jointCurves(const Animation& clip, int joint, int samplesPerKey = 8);

// The markers of every joint of `clip`, for `check`: one line each, joints in index order,
// each joint's markers by time. `names` (one per joint; a missing one reads "joint N"):
//   "forearm_l: keys 12 -> 13 (0.480 s): quaternion sign flip (stored path 250.0 deg)"
//   "forearm_l: keys 12 -> 13 (0.480 s): angular speed jumps from 10.0 to 800.0 deg/s"
std::vector<std::string> curveWarnings(const Animation& clip, std::span<const std::string> names);

}  // namespace core
