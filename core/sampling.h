#pragma once
// Sampling an animation at a time, and the playback clock.
//
// Key k sits at time k / keyRate. For time t: current = floor(t * keyRate), next = current + 1,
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

struct SampleOptions {
    bool looping = true;
    Interpolation interpolation = Interpolation::Slerp;
};

// Which two keys a time falls between.
struct KeyInterval {
    int current = 0;
    int next = 0;
    float ratio = 0.0f;  // in [0, 1)
};

// The key interval for time t (seconds) in a clip of frameCount keys (>= 1) at keyRate.
// Non-finite t is treated as 0.
KeyInterval keyIntervalAt(int frameCount, float keyRate, double t, bool looping);

// Blends two poses of equal joint count into `out` (resized as needed): positions lerp,
// orientations slerpShortest. ratio in [0, 1].
void interpolatePoses(const Pose& a, const Pose& b, float ratio, Pose& out);

// The pose of `animation` at time t into `out` (resized to the animation's joint count;
// no allocation when `out` already has that size). animation must have >= 1 key.
void sample(const Animation& animation, double t, const SampleOptions& options, Pose& out);

// Play/pause, speed (negative plays backwards), loop or once, seek.
//
// Frame-rate independent by construction: the clip time is computed from the wall time as
// anchorClipTime + (wall - anchorWall) * speed, and the anchor only moves when the state
// changes (play, pause, speed, seek). So the time at wall time W is the same however often
// update() was called before W. When not looping the time stops at either end and playing
// becomes false.
class Playback {
public:
    // duration: the clip's duration(looping) in seconds (>= 0).
    void setClip(double loopDuration, double onceDuration);
    void setLooping(bool looping);
    void setSpeed(double speed);
    void play(double wallTime);
    void pause(double wallTime);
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
    void reanchor(double wallTime);

    double m_loopDuration = 0.0;
    double m_onceDuration = 0.0;
    double m_speed = 1.0;
    bool m_looping = true;
    bool m_playing = false;
    double m_anchorWall = 0.0;
    double m_anchorClip = 0.0;
    double m_time = 0.0;
};

}  // namespace core
