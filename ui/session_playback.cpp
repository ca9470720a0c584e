// Session: the playback clock, sampling (interpolation space, blending), and the check that
// the chosen backend can play the current clip.
#include <algorithm>
#include <cmath>

#include "core/skinning/method_module.h"
#include "ui/session.h"

namespace ui {

// --- Playback ---------------------------------------------------------------------------

void Session::syncPlaybackClip() {
    const core::Animation* animation = currentAnimation();
    const double wall = now();
    m_playback.update(wall);
    if (animation)
        m_playback.setClip(animation->duration(true), animation->duration(false));
    else
        m_playback.setClip(0.0, 0.0);
}

void Session::setCurrentClip(int index) {
    if (index < -1 || index >= static_cast<int>(clips().size()) || index == m_currentClip) return;
    const bool wasPlaying = isPlaying();
    m_currentClip = index;
    if (m_blendClip == index) clearBlend();
    syncPlaybackClip();
    checkBackendFitsClip();
    updatePose();
    emit currentClipChanged(index);
    emit timeChanged(time());
    if (wasPlaying != isPlaying()) emit playingChanged(isPlaying());
}

void Session::afterClockChange(double previousTime, bool previouslyPlaying) {
    if (time() != previousTime) {
        updatePose();
        emit timeChanged(time());
    }
    if (isPlaying() != previouslyPlaying) {
        if (isPlaying() || isCrossfading())
            m_playTimer.start();
        else
            m_playTimer.stop();
        emit playingChanged(isPlaying());
    }
}

void Session::tick() {
    m_lastTick = now();
    ++m_ticks;
    const double t = time();
    const bool playing = isPlaying();
    m_playback.update(now());
    if (isCrossfading()) advanceCrossfade();
    afterClockChange(t, playing);
}

void Session::onPlayTimer() {
    // A viewport driving the clock ticks before each frame: the timer only stands in when
    // frames stopped coming (the viewport hidden or covered).
    if (m_frameDriven && now() - m_lastTick < kFrameStallMs * 1e-3) return;
    if (m_frameDriven) ++m_stallTicks;
    tick();
}

void Session::setFrameDriven(bool driven) {
    if (driven == m_frameDriven) return;
    m_frameDriven = driven;
    m_lastTick = now();  // give the first frame a stall period to arrive
    m_playTimer.setInterval(driven ? kFrameStallMs : kPlayTimerMs);
}

void Session::setTime(double seconds) {
    const double t = time();
    const bool playing = isPlaying();
    m_playback.seek(seconds, now());
    afterClockChange(t, playing);
}

void Session::setPlaying(bool playing) {
    if (playing == isPlaying()) return;
    const double t = time();
    if (playing && currentAnimation())
        m_playback.play(now());
    else
        m_playback.pause(now());
    afterClockChange(t, !playing);
}

void Session::setSpeed(double speed) {
    if (!std::isfinite(speed) || speed == this->speed()) return;
    const double t = time();
    const bool playing = isPlaying();
    m_playback.update(now());
    m_playback.setSpeed(speed);
    emit speedChanged(speed);
    afterClockChange(t, playing);
}

void Session::setLooping(bool looping) {
    if (looping == isLooping()) return;
    const double t = time();
    const bool playing = isPlaying();
    m_playback.update(now());
    m_playback.setLooping(looping);
    updatePose();  // the sampler's wrap rule changed with it
    emit loopingChanged(looping);
    afterClockChange(t, playing);
}

void Session::setInterpolation(core::Interpolation interpolation) {
    if (interpolation == m_interpolation) return;
    m_interpolation = interpolation;
    updatePose();
    emit interpolationChanged(interpolation);
}

void Session::setInterpolationSpace(core::InterpolationSpace space) {
    if (space == m_interpolationSpace) return;
    m_interpolationSpace = space;
    updatePose();
    emit interpolationSpaceChanged(space);
}

core::KeyInterval Session::keyInterval() const {
    const core::Animation* animation = currentAnimation();
    if (!animation) return {};
    return core::clipKeyIntervalAt(*animation, time(), isLooping());
}

void Session::stepKey(int delta) {
    const core::Animation* animation = currentAnimation();
    if (!animation || delta == 0) return;
    setPlaying(false);
    const core::KeyInterval key = keyInterval();
    // Between two keys, one step back lands on the key just passed.
    const int from = (delta < 0 && key.ratio > 0.0f) ? key.current + 1 : key.current;
    const int frames = animation->frameCount();
    int target = from + delta;
    if (isLooping())
        target = ((target % frames) + frames) % frames;
    else
        target = std::clamp(target, 0, frames - 1);
    setTime(animation->keyTime(target));
}

void Session::goToKey(int key) {
    const core::Animation* animation = currentAnimation();
    if (!animation) return;
    setPlaying(false);
    setTime(animation->keyTime(std::clamp(key, 0, animation->frameCount() - 1)));
}

void Session::goToFirstKey() {
    setPlaying(false);
    setTime(0.0);
}

void Session::goToLastKey() {
    const core::Animation* animation = currentAnimation();
    if (!animation) return;
    setPlaying(false);
    setTime(animation->keyTime(animation->frameCount() - 1));
}

// --- Blending ---------------------------------------------------------------------------

const core::Animation* Session::blendAnimation() const {
    return m_document->animation(m_blendClip);
}

void Session::setBlendClip(int index) {
    if (index < -1 || index >= static_cast<int>(clips().size()) || index == m_currentClip)
        index = -1;
    if (index == m_blendClip) return;
    m_crossfadeSeconds = 0.0;
    m_blendClip = index;
    updatePose();
    emit blendChanged();
}

void Session::setBlendWeight(double weight) {
    if (!std::isfinite(weight)) return;
    weight = std::clamp(weight, 0.0, 1.0);
    if (weight == m_blendWeight) return;
    m_blendWeight = weight;
    if (blendAnimation()) updatePose();
    emit blendChanged();
}

void Session::crossfadeTo(int index, double seconds) {
    if (index < 0 || index >= static_cast<int>(clips().size()) || index == m_currentClip) return;
    if (!(seconds > 0.0) || !std::isfinite(seconds) || !currentAnimation()) {
        const double t = time();
        setCurrentClip(index);
        setTime(t);
        return;
    }
    // From the weight already shown when blending with that clip (no jump), else from 0.
    if (index != m_blendClip) m_blendWeight = 0.0;
    m_blendClip = index;
    m_crossfadeFrom = m_blendWeight;
    m_crossfadeSeconds = seconds;
    m_crossfadeStart = now();
    m_playTimer.start();
    updatePose();
    emit blendChanged();
}

void Session::advanceCrossfade() {
    const double progress = std::clamp((now() - m_crossfadeStart) / m_crossfadeSeconds, 0.0, 1.0);
    const double weight = m_crossfadeFrom + (1.0 - m_crossfadeFrom) * progress;
    if (weight < 1.0) {
        if (weight != m_blendWeight) {
            m_blendWeight = weight;
            updatePose();
            emit blendChanged();
        }
        return;
    }
    // Done: the target becomes the current clip at the time both were playing.
    const double t = time();
    const int target = m_blendClip;
    clearBlend();
    setCurrentClip(target);
    setTime(t);
    if (!isPlaying()) m_playTimer.stop();
    emit blendChanged();
}

void Session::clearBlend() {
    m_blendClip = -1;
    m_blendWeight = 0.0;
    m_crossfadeSeconds = 0.0;
}

// --- Sampling ---------------------------------------------------------------------------

void Session::updatePose() {
    if (!character()) {
        m_pose = core::Pose();
    } else if (const core::Animation* animation = m_poseOnBind ? nullptr : currentAnimation()) {
        const core::SampleOptions options{isLooping(), m_interpolation, m_interpolationSpace};
        const core::Animation* other = blendAnimation();
        if (other && other->jointCount() == animation->jointCount() && m_blendWeight > 0.0) {
            // Both clips into buffers kept across frames, then the blend: nothing allocates.
            core::sample(*animation, time(), options, m_clipPose);
            core::sample(*other, time(), options, m_blendPose);
            const core::Skeleton& s = character()->skeleton;
            core::blendPoses(s.parents(), s.topologicalOrder(), m_clipPose, m_blendPose,
                             static_cast<float>(m_blendWeight), m_pose);
        } else {
            core::sample(*animation, time(), options, m_pose);
        }
    } else {
        m_pose = character()->bindPose;
    }
    applyPoseEdits();
    m_deformedDirty = true;
    emit poseChanged();
}

// --- Backend against the clip -----------------------------------------------------------

void Session::checkBackendFitsClip() {
    const core::Animation* animation = currentAnimation();
    const core::BackendInfo* chosen = backends().find(m_backendName.toStdString());
    if (!character() || !animation || !chosen || !chosen->module) return;
    // The check of core::acceptsClip(), done here to name the joint in the notice.
    if (!chosen->module->rigidJointsOnly) return;
    const std::optional<core::ScaledJoint> scaled = core::findScaledJoint(*character(), *animation);
    if (!scaled) return;
    // A seed-formula backend on a clip that scales joints: the matrix palette of the same
    // device plays it exactly. The notice leads with what happened (it is shown on one line).
    const char* fallback =
        chosen->device == core::SkinningDevice::Gpu ? "gpu-lbs-palette" : "cpu-lbs-palette";
    if (!backends().find(fallback)) return;
    const QString joint = QString::fromStdString(character()->skeleton.name(scaled->joint));
    m_backendNotice =
        tr("Switched to %1: clip '%2' scales joint '%3' (by up to %4 at %5 s) and %6 (%7) assumes "
           "rigid joints.")
            .arg(QString::fromLatin1(fallback), QString::fromStdString(animation->name()), joint)
            .arg(scaled->largest, 0, 'g', 3)
            .arg(scaled->time, 0, 'g', 4)
            .arg(m_backendName, QString::fromLatin1(chosen->module->label));
    m_backendName = QString::fromLatin1(fallback);
    prepareCpuBackend();
    emit backendNameChanged(m_backendName);
    emit backendNoticeChanged(m_backendNotice);
}

}  // namespace ui
