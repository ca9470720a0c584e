#pragma once
// The timeline: clip chooser, transport (first, step back, play/pause, step forward, last),
// a scrub slider with a tick per key frame and under it the selected joint's keys (a one-row
// dope sheet, internal::KeyTrack), speed (negative plays backwards), loop,
// interpolation (slerp / nearest key) and its space (local joint channels / world poses),
// the current time and key frame, and blending: a second clip mixed in by a weight, or a
// crossfade to it over a chosen time. The transport actions carry the
// standard shortcuts (Space, Left, Right, Home, End); the main window puts them in its
// Playback menu so the shortcuts work wherever the focus is (text fields excepted).

#include <QDockWidget>
#include <QPointer>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLayout;
class QSlider;
class QSpinBox;

namespace ui {

class Session;
namespace internal {
class KeyTrack;
}

class TimelineDock : public QDockWidget {
    Q_OBJECT
public:
    // Slider steps per key frame.
    static constexpr int kStepsPerKey = 100;

    // The slider over a clip of `duration` seconds and `keyRate` keys per second (looping,
    // a seed clip's duration includes the blend from its last key into its first):
    // kStepsPerKey steps per key, fewer when the steps would pass 2^30 (a huge key count in
    // a file: the slider's range is an int). No steps for a clip without duration.
    struct SliderScale {
        int steps = 0;
        double stepsPerSecond = 0.0;
        double stepsPerKey = 1.0;
    };
    static SliderScale sliderScale(double duration, float keyRate);

    explicit TimelineDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    // Play/pause, step back, step forward, first key, last key.
    QList<QAction*> playbackActions() const;
    QAction* playAction() const { return m_play; }
    QSlider* slider() const { return m_slider; }
    QComboBox* clipCombo() const { return m_clips; }
    QComboBox* spaceCombo() const { return m_space; }
    QComboBox* blendCombo() const { return m_blendClip; }
    internal::KeyTrack* keyTrack() const { return m_keyTrack; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void createActions();
    QWidget* createControls();
    void createWidgets();
    QLayout* layoutControls();
    void connectControls();
    void onClipsChanged();
    void onCurrentClipChanged();
    void onTimeChanged();
    void onPlayingChanged();
    void onSliderMoved(int value);
    QLayout* layoutBlend();
    void connectBlend();
    void onBlendChanged();
    void refreshBlendClips();
    void updateSliderRange();
    void updateEnabled();
    void refreshKeyTrack();

    QPointer<Session> m_session;
    QAction* m_play = nullptr;
    QAction* m_stepBack = nullptr;
    QAction* m_stepForward = nullptr;
    QAction* m_first = nullptr;
    QAction* m_last = nullptr;
    QComboBox* m_clips = nullptr;
    QSlider* m_slider = nullptr;
    internal::KeyTrack* m_keyTrack = nullptr;  // the selected joint's keys, under the slider
    double m_stepsPerSecond = 0.0;             // slider steps per second of the current clip
    QDoubleSpinBox* m_speed = nullptr;
    QCheckBox* m_loop = nullptr;
    QComboBox* m_interpolation = nullptr;
    QComboBox* m_space = nullptr;
    QComboBox* m_blendClip = nullptr;
    QDoubleSpinBox* m_blendWeight = nullptr;
    QDoubleSpinBox* m_crossfadeSeconds = nullptr;
    QAction* m_crossfade = nullptr;
    QLabel* m_timeLabel = nullptr;
    QSpinBox* m_keySpin = nullptr;  // the current key, typed into to go to one
    QLabel* m_keyLabel = nullptr;   // "/ last" on a key, "→ next (ratio)" between keys
    bool m_updating = false;        // set while the dock writes its own widgets
    bool m_resumeAfterScrub = false;
};

}  // namespace ui
