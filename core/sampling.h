#pragma once
// Sampling an animation at a time, and the playback clock.
//
// A time is placed in the clip (wrapped when looping, clamped when played once), then each
// channel is evaluated on its own keys (interpolation space Local, the default: what files,
// Blender and engines mean) and forward kinematics walks the clip's hierarchy; or (space
// World, the seed lab's method, kept for teaching) the world poses at the clip's two
// surrounding keys are blended: positions lerped and orientations slerped in world space,
// which shortens bones between keys. Both agree at every key.
//
// Seed clips (Animation::isSeedGrid()) place times on their key grid with keyIntervalAt():
// key k sits at time k / keyRate. For time t: current = floor(t * keyRate), next = current + 1,
// ratio = t * keyRate - current in [0, 1). When looping, t wraps into [0, frameCount/keyRate)
// and next wraps to key 0 after the last key; when not looping, t is clamped to
// [0, (frameCount-1)/keyRate] and next is clamped to the last key. A 1-key clip is constant.
// Positions are lerped and orientations slerped on the shortest arc (Interpolation::Slerp),
// or the current key is taken as is (Interpolation::Nearest: the seed lab's first, jerky step).

#include <span>

#include "core/animation.h"
#include "core/pose.h"

namespace core {

enum class Interpolation { Slerp, Nearest };
enum class InterpolationSpace { Local, World };

struct SampleOptions {
    bool looping = true;
    // Slerp: each channel as the file says (step, linear / slerp, cubic spline), or the
    // world poses blended. Nearest: the key at or before the time (every channel stepped).
    Interpolation interpolation = Interpolation::Slerp;
    InterpolationSpace space = InterpolationSpace::Local;
};

// Which two keys a time falls between.
struct KeyInterval {
    int current = 0;
    int next = 0;
    float ratio = 0.0f;  // in [0, 1)
};

// The key interval for time t (seconds) in a clip of frameCount keys (>= 1) at keyRate.
// Non-finite t is treated as 0; frameCount <= 1 or a non-positive / non-finite keyRate give
// {0, 0, 0}. Negative t wraps when looping (floor-mod) and clamps to key 0 when not. The
// looping phase is exact for every finite t (t * keyRate is carried in two doubles through
// the wrap), so a time of 1e25 s plays the key it names; a t * keyRate that overflows
// (|t| > ~1e307) plays key 0.
// A ratio within 2^-24 of 1 (t * keyRate a rounding error below an integer k) is returned
// as key k with ratio 0 instead, and one within 2^-24 of 0 as ratio 0: the same pose to
// float precision, the ratio stays < 1, and a time computed as k / keyRate lands on key k
// exactly (so sample() returns that key bit for bit). current and next are in
// [0, frameCount).
KeyInterval keyIntervalAt(int frameCount, float keyRate, double t, bool looping);

// Blends two poses of equal joint count (asserted) into `out` (resized as needed; no
// allocation when it already has that size): positions (1 - ratio) a + ratio b, orientations
// slerpShortest. ratio in [0, 1]. `out` may be a or b (joints are blended one by one).
void interpolatePoses(const Pose& a, const Pose& b, float ratio, Pose& out);

// The pose of `animation` at time t into `out` (resized to the animation's joint count; no
// allocation once `out` has that size and the thread has sampled a clip of this size). At a
// key time, and with Interpolation::Nearest, `out` equals sampleAtKey() bit for bit (both
// spaces). A non-finite t is 0.
void sample(const Animation& animation, double t, const SampleOptions& options, Pose& out);

// The world pose at key `frame` (0 <= frame < frameCount()): forward kinematics of every
// channel's value at keyTime(frame).
void sampleAtKey(const Animation& animation, int frame, Pose& out);

// Which two keys of the clip (Animation::keyTimes()) a time falls between, placed in the
// clip like sample() does: keyIntervalAt() for seed clips, a search of the key times
// otherwise (a ratio within 2^-24 of 0 or 1 snaps to the key).
KeyInterval clipKeyIntervalAt(const Animation& animation, double t, bool looping);

// Crossfade of two poses of one skeleton in local joint space: per joint the local
// translation (and scale) lerped and the local rotation slerped on the shortest arc, with
// `weight` of b, then forward kinematics. weight 0 gives a exactly, 1 gives b exactly;
// clamped to [0, 1]. `parents` are the skeleton's (one per joint, -1 for roots) and
// `order` a parents-first order of the joints (Skeleton::topologicalOrder()).
void blendPoses(std::span<const int> parents, std::span<const int> order, const Pose& a,
                const Pose& b, float weight, Pose& out);

// Play/pause, speed (negative plays backwards), loop or once, seek.
//
// Frame-rate independent by construction: the clip time is computed from the wall time as
// anchorClipTime + (wall - anchorWall) * speed, wrapped into [0, loopDuration) when looping
// or clamped to [0, onceDuration] when not, and the anchor only moves when the state changes
// (setClip, setLooping, setSpeed, play, pause, seek, and stopping at an end). So the time at
// wall time W is the same, bit for bit, however often update() was called before W: every
// method that takes a wall time first advances the clock to it exactly as update() would.
// When not looping the time stops at the end it runs into (onceDuration going forwards, 0
// going backwards) and playing becomes false; speed 0 never runs into an end.
//
// setLooping() and setSpeed() take no wall time: they re-anchor at the last wall time seen
// by update(), play(), pause() or seek() (0 before any). Call update(now) first for the
// change to take effect at `now`. Wall times are seconds and should not decrease; a
// non-finite wall time is ignored (nothing advances), setSpeed() ignores a non-finite speed
// and seek() to a non-finite clip time goes to 0. A default Playback has no clip (both
// durations 0): time stays 0. Nothing allocates.
class Playback {
public:
    // The clip's Animation::duration(true) and duration(false), seconds (negative or
    // non-finite count as 0). Resets the time to 0, anchored at the last wall time seen;
    // keeps the playing state, speed and looping mode.
    void setClip(double loopDuration, double onceDuration);
    // Switching loop -> once clamps a time past the last key (the last -> first blend) to
    // onceDuration. Continuous otherwise. No-op when unchanged.
    void setLooping(bool looping);
    // Any finite value; negative plays backwards, 0 holds the time. Continuous.
    void setSpeed(double speed);
    // Starts from the current time. Once mode resting at the end the speed heads into
    // (onceDuration for speed > 0, 0 for speed < 0) restarts from the other end instead.
    // No-op (apart from advancing) when already playing.
    void play(double wallTime);
    // Freezes the time reached at wallTime.
    void pause(double wallTime);
    // Jumps to clipTime (wrapped or clamped like the running time) at wallTime; keeps the
    // playing state.
    void seek(double clipTime, double wallTime);
    // Advances the clock to wallTime (seconds, monotonic) and returns the clip time.
    double update(double wallTime);

    double time() const { return m_time; }
    double speed() const { return m_speed; }
    bool isPlaying() const { return m_playing; }
    bool isLooping() const { return m_looping; }
    double duration() const { return m_looping ? m_loopDuration : m_onceDuration; }

private:
    double clipTimeAt(double wallTime) const;
    double placeInClip(double clipTime) const;  // wrap (loop) or clamp (once)
    void advance(double wallTime);              // update() without the return value
    void reanchor(double wallTime);

    double m_loopDuration = 0.0;
    double m_onceDuration = 0.0;
    double m_speed = 1.0;
    bool m_looping = true;
    bool m_playing = false;
    double m_anchorWall = 0.0;
    double m_anchorClip = 0.0;
    double m_time = 0.0;
    double m_lastWall = 0.0;  // last wall time seen; where setSpeed/setLooping re-anchor
};

}  // namespace core
