// Sampling an animation at a time, and the frame-rate independent playback clock.
//
// The seed lab (NOTES.md, questions 2-4) keeps frame_current / frame_next and a ratio between
// them; here they come from the time alone (keyIntervalAt), so nothing accumulates per frame.
// Orientations use slerpShortest (Shoemake 1985, see quaternion.cpp).

#include "core/sampling.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"
#include "core/internal/clip_evaluation.h"
#include "core/quaternion.h"
#include "core/skinning/skinning_math.h"

namespace core {

namespace {

// Proper floor-mod of x into [0, period) for period > 0. std::fmod is exact; adding the
// period to a tiny negative remainder can round up to the period itself, which maps to 0.
double wrap(double x, double period) {
    double r = std::fmod(x, period);
    if (r < 0.0) r += period;
    if (!(r < period) || !(r >= 0.0)) r = 0.0;
    return r;
}

// Ratios within this of 0 or 1 are rounding noise of t * keyRate (double) and of the float
// ratio itself: 2^-24, half the spacing of floats just below 1.
constexpr double kRatioSnap = 1.0 / 16777216.0;

// Key position u (in keys, already wrapped / clamped) split into current key and ratio.
// A ratio within kRatioSnap of 1 is the next key with ratio 0 (same pose, keeps ratio < 1
// and current in range); one within kRatioSnap of 0 is 0. So t = k / keyRate lands on key k
// exactly even when t * keyRate comes out one ulp above or below k.
KeyInterval split(double u, int frameCount, bool looping) {
    const int last = frameCount - 1;
    KeyInterval k;
    k.current = std::clamp(static_cast<int>(std::floor(u)), 0, last);
    const double ratio = u - k.current;
    if (ratio > 1.0 - kRatioSnap) {
        k.current = k.current == last ? (looping ? 0 : last) : k.current + 1;
    } else if (ratio >= kRatioSnap) {
        k.ratio = static_cast<float>(ratio);  // < 1 - 2^-24, so the float stays < 1
    }
    if (looping) {
        k.next = k.current == last ? 0 : k.current + 1;
    } else {
        k.next = std::min(k.current + 1, last);
        if (k.current == last) k.ratio = 0.0f;
    }
    return k;
}

}  // namespace

KeyInterval keyIntervalAt(int frameCount, float keyRate, double t, bool looping) {
    if (frameCount <= 1 || !(keyRate > 0.0f) || !std::isfinite(keyRate)) return {};
    if (!std::isfinite(t)) t = 0.0;
    double u = t * static_cast<double>(keyRate);
    if (looping) {
        // The product's rounding error (fma gives it exactly: keyRate is a float, so t *
        // keyRate is hi + lo in two doubles) is added after the wrap: the phase stays exact
        // for any finite t, where t * keyRate alone is wrong by more than a period past ~1e17.
        const double lo = std::isfinite(u) ? std::fma(t, static_cast<double>(keyRate), -u) : 0.0;
        u = std::isfinite(u) ? wrap(wrap(u, frameCount) + wrap(lo, frameCount), frameCount) : 0.0;
    } else {
        u = std::clamp(u, 0.0, static_cast<double>(frameCount - 1));
    }
    return split(u, frameCount, looping);
}

void interpolatePoses(const Pose& a, const Pose& b, float ratio, Pose& out) {
    SKIN_ASSERT(a.jointCount() == b.jointCount(),
                "core::interpolatePoses(): poses have different joint counts");
    const int n = a.jointCount();
    out.resize(n);
    const float s = ratio;
    const float r = 1.0f - ratio;
    for (int j = 0; j < n; ++j) {
        const auto i = static_cast<size_t>(j);
        // (1 - s) a + s b rather than a + s (b - a): exact at both ends.
        out.positions[i] = r * a.positions[i] + s * b.positions[i];
        out.orientations[i] = slerpShortest(a.orientations[i], b.orientations[i], s);
    }
}

namespace {

internal::Scratch& threadScratch() {
    thread_local internal::Scratch scratch;
    return scratch;
}

// The pose at an evaluation point: channels, then forward kinematics.
void poseAt(const Animation& animation, const internal::EvaluationPoint& at, Pose& out) {
    internal::Scratch& s = threadScratch();
    internal::evaluateLocal(animation, at, s.local);
    internal::forwardKinematics(animation, s, out);
}

internal::EvaluationPoint atKey(const Animation& animation, int frame) {
    internal::EvaluationPoint at;
    at.time = animation.keyTime(frame);
    at.onGrid = animation.isSeedGrid();
    at.current = at.next = frame;
    return at;
}

// The time placed in the clip: wrapped into [0, loop duration) or clamped to [0, duration].
double placeTime(const Animation& animation, double t, bool looping) {
    if (!std::isfinite(t)) return 0.0;
    if (looping) {
        const double period = animation.duration(true);
        return period > 0.0 ? wrap(t, period) : 0.0;
    }
    return std::clamp(t, 0.0, animation.duration(false));
}

void blendWorld(const Pose& a, const Pose& b, float ratio, Pose& out) {
    interpolatePoses(a, b, ratio, out);
    if (a.hasScale() || b.hasScale()) {
        out.scales.resize(a.positions.size());
        for (size_t j = 0; j < out.scales.size(); ++j)
            out.scales[j] = (1.0f - ratio) * a.scale(int(j)) + ratio * b.scale(int(j));
    } else {
        out.scales.clear();
    }
}

}  // namespace

KeyInterval clipKeyIntervalAt(const Animation& animation, double t, bool looping) {
    if (animation.isSeedGrid())
        return keyIntervalAt(animation.frameCount(), animation.keyRate(), t, looping);
    const auto times = animation.keyTimes();
    const double time = placeTime(animation, t, looping);
    KeyInterval k;
    if (times.size() <= 1 || time <= times.front()) return k;
    const int last = static_cast<int>(times.size()) - 1;
    if (time >= times.back()) {
        k.current = k.next = last;
        return k;
    }
    k.current =
        static_cast<int>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
    k.next = k.current + 1;
    const double ratio =
        (time - times[size_t(k.current)]) / (times[size_t(k.next)] - times[size_t(k.current)]);
    if (ratio > 1.0 - kRatioSnap) {
        k.current = k.next;
        k.next = std::min(k.current + 1, last);
    } else if (ratio >= kRatioSnap) {
        k.ratio = static_cast<float>(ratio);
    }
    return k;
}

void sampleAtKey(const Animation& animation, int frame, Pose& out) {
    poseAt(animation, atKey(animation, frame), out);
}

void sample(const Animation& animation, double t, const SampleOptions& options, Pose& out) {
    SKIN_ASSERT(animation.frameCount() >= 1, "core::sample(): animation has no key");
    const KeyInterval k = clipKeyIntervalAt(animation, t, options.looping);
    if (options.interpolation == Interpolation::Nearest || k.ratio == 0.0f) {
        sampleAtKey(animation, k.current, out);  // exactly the key, bit for bit
        return;
    }
    if (options.space == InterpolationSpace::World) {
        thread_local Pose a, b;
        sampleAtKey(animation, k.current, a);
        sampleAtKey(animation, k.next, b);
        blendWorld(a, b, k.ratio, out);
        return;
    }
    internal::EvaluationPoint at;
    if (animation.isSeedGrid()) {
        at.onGrid = true;
        at.current = k.current;
        at.next = k.next;
        at.ratio = k.ratio;
    } else {
        at.time = placeTime(animation, t, options.looping);
    }
    poseAt(animation, at, out);
}

namespace {

// Joint j's transform relative to its parent, from two world poses: translation in the
// parent's scaled frame, rotation, and the scale part left after the parent's.
LocalTransform relativeToParent(const Pose& p, int j, int parent, glm::dmat3& localScale) {
    const glm::dvec3 x(p.positions[size_t(j)]);
    const glm::dquat q = toDouble(p.orientations[size_t(j)]);
    const glm::dmat3 sj(p.scale(j));
    if (parent < 0) {
        localScale = sj;
        return {x, q, glm::dvec3(1.0)};
    }
    const glm::dquat qp = toDouble(p.orientations[size_t(parent)]);
    const glm::dmat3 sp(p.scale(parent));
    const glm::dquat r = glm::inverse(qp) * q;
    const glm::dmat3 rm = glm::mat3_cast(glm::normalize(r));
    localScale = glm::inverse(glm::transpose(rm) * sp * rm) * sj;
    const glm::dvec3 offset =
        glm::inverse(sp) * rotateDouble(glm::conjugate(glm::normalize(qp)),
                                        x - glm::dvec3(p.positions[size_t(parent)]));
    return {offset, r, glm::dvec3(1.0)};
}

}  // namespace

void blendPoses(std::span<const int> parents, std::span<const int> order, const Pose& a,
                const Pose& b, float weight, Pose& out) {
    SKIN_ASSERT(a.jointCount() == b.jointCount() && parents.size() == size_t(a.jointCount()) &&
                    order.size() == parents.size(),
                "core::blendPoses(): poses and skeleton differ in joint count");
    if (!(weight > 0.0f)) {
        out = a;
        return;
    }
    if (weight >= 1.0f) {
        out = b;
        return;
    }
    const bool scaled = a.hasScale() || b.hasScale();
    const double w = weight;
    const size_t n = parents.size();
    thread_local std::vector<glm::dvec3> position;
    thread_local std::vector<glm::dquat> orientation;
    thread_local std::vector<glm::dmat3> scale;
    position.resize(n);
    orientation.resize(n);
    scale.resize(n);
    out.resize(static_cast<int>(n));
    if (scaled)
        out.scales.resize(n);
    else
        out.scales.clear();
    for (int j : order) {
        const int parent = parents[size_t(j)];
        glm::dmat3 sa, sb;
        const LocalTransform la = relativeToParent(a, j, parent, sa);
        const LocalTransform lb = relativeToParent(b, j, parent, sb);
        glm::dquat qb = lb.rotation;
        if (glm::dot(la.rotation, qb) < 0.0) qb = -qb;
        const glm::dquat r =
            glm::normalize(glm::slerp(glm::normalize(la.rotation), glm::normalize(qb), w));
        const glm::dvec3 t = (1.0 - w) * la.translation + w * lb.translation;
        const glm::dmat3 s = (1.0 - w) * sa + w * sb;
        const auto i = size_t(j);
        if (parent < 0) {
            position[i] = t;
            orientation[i] = r;
            scale[i] = s;
        } else {
            const auto p = size_t(parent);
            position[i] = position[p] + rotateDouble(orientation[p], scale[p] * t);
            orientation[i] = glm::normalize(orientation[p] * r);
            const glm::dmat3 rm = glm::mat3_cast(r);
            scale[i] = glm::transpose(rm) * scale[p] * rm * s;
        }
        out.positions[i] = glm::vec3(position[i]);
        out.orientations[i] = glm::quat(orientation[i]);
        if (scaled) out.scales[i] = glm::mat3(scale[i]);
    }
}

// ---------------------------------------------------------------------------------------
// Playback

namespace {

double sanitizeDuration(double d) {
    return std::isfinite(d) && d > 0.0 ? d : 0.0;
}

}  // namespace

double Playback::placeInClip(double clipTime) const {
    if (!std::isfinite(clipTime)) return 0.0;
    if (m_looping) return m_loopDuration > 0.0 ? wrap(clipTime, m_loopDuration) : 0.0;
    return std::clamp(clipTime, 0.0, m_onceDuration);
}

double Playback::clipTimeAt(double wallTime) const {
    if (!m_playing) return m_anchorClip;
    return placeInClip(m_anchorClip + (wallTime - m_anchorWall) * m_speed);
}

void Playback::advance(double wallTime) {
    if (!std::isfinite(wallTime)) return;
    m_lastWall = wallTime;
    m_time = clipTimeAt(wallTime);
    if (!m_playing || m_looping) return;
    const bool atEnd =
        (m_speed > 0.0 && m_time >= m_onceDuration) || (m_speed < 0.0 && m_time <= 0.0);
    if (atEnd) {
        // Stopping is a state change: anchor on the end itself, which every caller reaches
        // identically however often update() ran, so later results stay deterministic.
        m_playing = false;
        m_anchorClip = m_time;
        m_anchorWall = wallTime;
    }
}

void Playback::reanchor(double wallTime) {
    advance(wallTime);
    m_anchorClip = m_time;
    m_anchorWall = m_lastWall;
}

void Playback::setClip(double loopDuration, double onceDuration) {
    m_loopDuration = sanitizeDuration(loopDuration);
    m_onceDuration = sanitizeDuration(onceDuration);
    m_anchorClip = 0.0;
    m_anchorWall = m_lastWall;
    m_time = 0.0;
}

void Playback::setLooping(bool looping) {
    if (looping == m_looping) return;
    reanchor(m_lastWall);
    m_looping = looping;
    // Loop -> once: a time between the last key and the period (the last -> first blend)
    // clamps to the last key. Once -> loop: [0, onceDuration] already lies in the period.
    m_anchorClip = placeInClip(m_anchorClip);
    m_time = m_anchorClip;
}

void Playback::setSpeed(double speed) {
    if (!std::isfinite(speed) || speed == m_speed) return;
    reanchor(m_lastWall);
    m_speed = speed;
}

void Playback::play(double wallTime) {
    advance(wallTime);
    if (m_playing) return;
    reanchor(wallTime);
    // Once mode, resting at the end we would play towards: start over from the other end.
    if (!m_looping && m_speed > 0.0 && m_anchorClip >= m_onceDuration) m_anchorClip = 0.0;
    if (!m_looping && m_speed < 0.0 && m_anchorClip <= 0.0) m_anchorClip = m_onceDuration;
    m_time = m_anchorClip;
    m_playing = true;
}

void Playback::pause(double wallTime) {
    reanchor(wallTime);
    m_playing = false;
}

void Playback::seek(double clipTime, double wallTime) {
    advance(wallTime);
    m_anchorClip = placeInClip(clipTime);
    m_anchorWall = m_lastWall;
    m_time = m_anchorClip;
}

double Playback::update(double wallTime) {
    advance(wallTime);
    return m_time;
}

}  // namespace core
