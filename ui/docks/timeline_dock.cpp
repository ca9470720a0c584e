#include "ui/docks/timeline_dock.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

#include "core/analysis/joint_keys.h"
#include "ui/internal/key_track.h"
#include "ui/session.h"

namespace ui {

namespace {

// A key frame counter that takes any whole number typed in, the ones past the clip too
// (they go to its last key): a plain QSpinBox drops each keystroke that leaves the range,
// so typing 999 into 0..49 gave 9.
class KeySpinBox final : public QSpinBox {
public:
    QValidator::State validate(QString& text, int& pos) const override {
        const QString digits = text.mid(prefix().size()).trimmed();
        bool whole = false;
        const qlonglong value = digits.toLongLong(&whole);
        if (whole && value > maximum()) return QValidator::Acceptable;
        return QSpinBox::validate(text, pos);
    }
    int valueFromText(const QString& text) const override {
        bool whole = false;
        const qlonglong value = text.mid(prefix().size()).trimmed().toLongLong(&whole);
        if (whole && value > maximum()) return maximum();
        return QSpinBox::valueFromText(text);
    }
};

constexpr int kMinTickSpacingPx = 6;
// The slider's range is an int: a clip so long (a huge key count in its file) that
// kStepsPerKey steps per key would not fit gets fewer steps per key.
constexpr double kMaxSliderSteps = 1 << 30;

QToolButton* toolButton(QAction* action) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setAutoRaise(true);
    return button;
}

}  // namespace

TimelineDock::TimelineDock(QWidget* parent) : QDockWidget(tr("Timeline"), parent) {
    setObjectName(QStringLiteral("timelineDock"));
    createActions();
    setWidget(createControls());
    updateEnabled();
}

void TimelineDock::createActions() {
    auto make = [this](QStyle::StandardPixmap icon, const QString& text, const QKeySequence& key) {
        auto* action = new QAction(style()->standardIcon(icon), text, this);
        action->setShortcut(key);
        action->setToolTip(
            QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
        return action;
    };
    m_first = make(QStyle::SP_MediaSkipBackward, tr("First Key"), QKeySequence(Qt::Key_Home));
    m_stepBack = make(QStyle::SP_MediaSeekBackward, tr("Previous Key"), QKeySequence(Qt::Key_Left));
    m_play = make(QStyle::SP_MediaPlay, tr("Play"), QKeySequence(Qt::Key_Space));
    m_stepForward = make(QStyle::SP_MediaSeekForward, tr("Next Key"), QKeySequence(Qt::Key_Right));
    m_last = make(QStyle::SP_MediaSkipForward, tr("Last Key"), QKeySequence(Qt::Key_End));
    m_play->setObjectName(QStringLiteral("playAction"));
    connect(m_play, &QAction::triggered, this, [this] {
        if (m_session) m_session->togglePlaying();
    });
    connect(m_stepBack, &QAction::triggered, this, [this] {
        if (m_session) m_session->stepKey(-1);
    });
    connect(m_stepForward, &QAction::triggered, this, [this] {
        if (m_session) m_session->stepKey(1);
    });
    connect(m_first, &QAction::triggered, this, [this] {
        if (m_session) m_session->goToFirstKey();
    });
    connect(m_last, &QAction::triggered, this, [this] {
        if (m_session) m_session->goToLastKey();
    });
}

QWidget* TimelineDock::createControls() {
    createWidgets();
    auto* content = new QWidget;
    content->setLayout(layoutControls());
    connectControls();
    return content;
}

void TimelineDock::createWidgets() {
    m_clips = new QComboBox;
    m_clips->setObjectName(QStringLiteral("clipCombo"));
    m_clips->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_clips->setMinimumContentsLength(12);
    m_clips->setToolTip(tr("Clips loaded for this character (File ▸ Open Animation… adds more)"));
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("timeSlider"));
    m_slider->setTickPosition(QSlider::TicksBelow);
    m_slider->setToolTip(tr("Scrub: one tick per key frame"));
    m_keyTrack = new internal::KeyTrack(m_slider);
    m_speed = new QDoubleSpinBox;
    m_speed->setObjectName(QStringLiteral("speedSpin"));
    m_speed->setRange(-4.0, 4.0);
    m_speed->setSingleStep(0.25);
    m_speed->setDecimals(2);
    m_speed->setSuffix(QStringLiteral(" ×"));
    m_speed->setValue(1.0);
    m_speed->setToolTip(tr("Playback speed; negative values play backwards"));
    // Typed values take effect on Enter or focus loss: applying every keystroke ("0.2" of
    // "0.25") rewrote the text under the cursor and lost the rest of what was typed.
    m_speed->setKeyboardTracking(false);
    m_loop = new QCheckBox(tr("Loop"));
    m_loop->setObjectName(QStringLiteral("loopCheck"));
    m_loop->setChecked(true);
    m_interpolation = new QComboBox;
    m_interpolation->setObjectName(QStringLiteral("interpolationCombo"));
    m_interpolation->addItem(tr("Slerp"), int(core::Interpolation::Slerp));
    m_interpolation->addItem(tr("Nearest key"), int(core::Interpolation::Nearest));
    m_interpolation->setToolTip(
        tr("Between key frames: slerp blends positions and rotations smoothly; "
           "nearest key holds each key (jerky, the lab's first step)"));
    m_space = new QComboBox;
    m_space->setObjectName(QStringLiteral("spaceCombo"));
    m_space->addItem(tr("Local joints"), int(core::InterpolationSpace::Local));
    m_space->addItem(tr("World poses"), int(core::InterpolationSpace::World));
    m_space->setToolTip(
        tr("Where keys are interpolated. Local joints: each joint's channels relative to its "
           "parent, then the hierarchy (what files and engines do; bone lengths stay). World "
           "poses: the lab's lerp of world positions and slerp of world orientations between "
           "keys (bones shorten between keys)."));
    m_blendClip = new QComboBox;
    m_blendClip->setObjectName(QStringLiteral("blendCombo"));
    m_blendClip->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_blendClip->setMinimumContentsLength(12);
    m_blendClip->setToolTip(
        tr("A second clip mixed into the pose in local joint space, sampled at the same time"));
    m_blendWeight = new QDoubleSpinBox;
    m_blendWeight->setObjectName(QStringLiteral("blendWeightSpin"));
    m_blendWeight->setRange(0.0, 1.0);
    m_blendWeight->setSingleStep(0.1);
    m_blendWeight->setDecimals(2);
    m_blendWeight->setToolTip(
        tr("Weight of the second clip: 0 shows the current clip alone, 1 the second clip alone"));
    m_blendWeight->setKeyboardTracking(false);
    m_crossfadeSeconds = new QDoubleSpinBox;
    m_crossfadeSeconds->setObjectName(QStringLiteral("crossfadeSpin"));
    m_crossfadeSeconds->setRange(0.0, 10.0);
    m_crossfadeSeconds->setSingleStep(0.25);
    m_crossfadeSeconds->setDecimals(2);
    m_crossfadeSeconds->setSuffix(tr(" s"));
    m_crossfadeSeconds->setValue(0.5);
    m_crossfadeSeconds->setToolTip(tr("Length of the crossfade"));
    m_crossfadeSeconds->setKeyboardTracking(false);
    m_crossfade = new QAction(tr("Crossfade"), this);
    m_crossfade->setObjectName(QStringLiteral("crossfadeAction"));
    m_crossfade->setToolTip(
        tr("Blend from the current clip to the second one over the chosen time, then play it"));
    m_timeLabel = new QLabel;
    m_timeLabel->setObjectName(QStringLiteral("timeLabel"));
    // The key frame counter: shows the current key and takes one typed in (Enter goes there).
    m_keySpin = new KeySpinBox;
    m_keySpin->setObjectName(QStringLiteral("keySpin"));
    m_keySpin->setPrefix(tr("key "));
    m_keySpin->setKeyboardTracking(false);
    m_keySpin->setButtonSymbols(QAbstractSpinBox::NoButtons);
    m_keySpin->setToolTip(tr("The current key frame: type one and press Enter to go there"));
    m_keyLabel = new QLabel;
    m_keyLabel->setObjectName(QStringLiteral("keyLabel"));
    const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    m_timeLabel->setFont(mono);
    m_keyLabel->setFont(mono);
}

QLayout* TimelineDock::layoutControls() {
    auto* grid = new QGridLayout;
    grid->setContentsMargins(6, 4, 6, 4);
    auto* transport = new QHBoxLayout;
    transport->setSpacing(0);
    for (QAction* action : {m_first, m_stepBack, m_play, m_stepForward, m_last})
        transport->addWidget(toolButton(action));
    // Columns (transport | slider | time and key, clip | options) keep the dock narrow
    // enough to sit between the side docks at 1280 pixels with room for the joint tree.
    grid->addLayout(transport, 0, 0);
    grid->addWidget(m_slider, 0, 1);
    auto* clock = new QHBoxLayout;
    clock->addWidget(m_timeLabel);
    clock->addSpacing(8);
    clock->addWidget(m_keySpin);
    clock->addWidget(m_keyLabel);
    grid->addLayout(clock, 0, 2);
    auto* options = new QHBoxLayout;
    options->addWidget(new QLabel(tr("Speed")));
    options->addWidget(m_speed);
    options->addSpacing(8);
    options->addWidget(m_loop);
    options->addSpacing(8);
    options->addWidget(m_interpolation);
    options->addWidget(m_space);
    options->addStretch(1);
    grid->addWidget(m_keyTrack, 1, 1);
    grid->addWidget(m_clips, 2, 0);
    grid->addLayout(options, 2, 1, 1, 2);
    grid->addLayout(layoutBlend(), 3, 0, 1, 3);
    grid->setVerticalSpacing(2);
    grid->setColumnStretch(1, 1);
    return grid;
}

QLayout* TimelineDock::layoutBlend() {
    auto* blend = new QHBoxLayout;
    blend->addWidget(new QLabel(tr("Blend with")));
    blend->addWidget(m_blendClip);
    blend->addWidget(new QLabel(tr("weight")));
    blend->addWidget(m_blendWeight);
    blend->addSpacing(8);
    auto* crossfade = toolButton(m_crossfade);
    crossfade->setToolButtonStyle(Qt::ToolButtonTextOnly);
    crossfade->setAutoRaise(false);
    blend->addWidget(crossfade);
    blend->addWidget(new QLabel(tr("over")));
    blend->addWidget(m_crossfadeSeconds);
    blend->addStretch(1);
    return blend;
}

void TimelineDock::connectBlend() {
    // Item 0 is "none"; item i + 1 is clip i (the current clip's item is disabled).
    connect(m_blendClip, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_session && !m_updating) m_session->setBlendClip(index - 1);
    });
    connect(m_blendWeight, &QDoubleSpinBox::valueChanged, this, [this](double w) {
        if (m_session && !m_updating) m_session->setBlendWeight(w);
    });
    connect(m_crossfade, &QAction::triggered, this, [this] {
        if (m_session)
            m_session->crossfadeTo(m_blendClip->currentIndex() - 1, m_crossfadeSeconds->value());
    });
}

void TimelineDock::refreshBlendClips() {
    m_updating = true;
    m_blendClip->clear();
    m_blendClip->addItem(tr("none"));
    if (m_session)
        for (const Clip& clip : m_session->document()->clips())
            m_blendClip->addItem(QString::fromStdString(clip.animation->name()));
    m_updating = false;
    onBlendChanged();
}

void TimelineDock::onBlendChanged() {
    m_updating = true;
    const int current = m_session ? m_session->currentClip() : -1;
    for (int i = 1; i < m_blendClip->count(); ++i)
        if (auto* model = qobject_cast<QStandardItemModel*>(m_blendClip->model()))
            model->item(i)->setEnabled(i - 1 != current);
    m_blendClip->setCurrentIndex(m_session ? m_session->blendClip() + 1 : 0);
    m_blendWeight->setValue(m_session ? m_session->blendWeight() : 0.0);
    const bool other = m_session && m_session->blendClip() >= 0;
    m_blendWeight->setEnabled(other && !m_session->isCrossfading());
    m_crossfade->setEnabled(other && !m_session->isCrossfading() && m_session->currentAnimation());
    m_updating = false;
}

void TimelineDock::connectControls() {
    connect(m_clips, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_session && !m_updating) m_session->setCurrentClip(index);
    });
    connect(m_slider, &QSlider::valueChanged, this, &TimelineDock::onSliderMoved);
    connect(m_keyTrack, &internal::KeyTrack::keyClicked, this, [this](double seconds) {
        if (!m_session) return;
        m_session->setPlaying(false);
        m_session->setTime(seconds);
    });
    connect(m_keySpin, &QSpinBox::valueChanged, this, [this](int key) {
        if (m_session) m_session->goToKey(key);
    });
    connect(m_slider, &QSlider::sliderPressed, this, [this] {
        m_resumeAfterScrub = m_session && m_session->isPlaying();
        if (m_session) m_session->setPlaying(false);
    });
    connect(m_slider, &QSlider::sliderReleased, this, [this] {
        if (m_session && m_resumeAfterScrub) m_session->setPlaying(true);
        m_resumeAfterScrub = false;
    });
    connect(m_speed, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_session && !m_updating) m_session->setSpeed(v);
    });
    connect(m_loop, &QCheckBox::toggled, this, [this](bool on) {
        if (m_session && !m_updating) m_session->setLooping(on);
    });
    connect(m_interpolation, &QComboBox::currentIndexChanged, this, [this](int) {
        if (m_session && !m_updating)
            m_session->setInterpolation(
                core::Interpolation(m_interpolation->currentData().toInt()));
    });
    connect(m_space, &QComboBox::currentIndexChanged, this, [this](int) {
        if (m_session && !m_updating)
            m_session->setInterpolationSpace(
                core::InterpolationSpace(m_space->currentData().toInt()));
    });
    connectBlend();
}

void TimelineDock::resizeEvent(QResizeEvent* event) {
    QDockWidget::resizeEvent(event);
    updateSliderRange();  // the tick spacing follows the slider's width
}

QList<QAction*> TimelineDock::playbackActions() const {
    return {m_play, m_stepBack, m_stepForward, m_first, m_last};
}

void TimelineDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::clipsChanged, this, &TimelineDock::onClipsChanged);
        connect(m_session, &Session::currentClipChanged, this, &TimelineDock::onCurrentClipChanged);
        connect(m_session, &Session::timeChanged, this, &TimelineDock::onTimeChanged);
        connect(m_session, &Session::playingChanged, this, &TimelineDock::onPlayingChanged);
        connect(m_session, &Session::loopingChanged, this, [this](bool on) {
            const QSignalBlocker block(m_loop);
            m_loop->setChecked(on);
            updateSliderRange();
        });
        connect(m_session, &Session::speedChanged, this, [this](double v) {
            m_updating = true;
            m_speed->setValue(v);
            m_updating = false;
        });
        connect(m_session, &Session::interpolationChanged, this, [this](core::Interpolation i) {
            const QSignalBlocker block(m_interpolation);
            m_interpolation->setCurrentIndex(m_interpolation->findData(int(i)));
            onTimeChanged();
        });
        connect(m_session, &Session::interpolationSpaceChanged, this,
                [this](core::InterpolationSpace space) {
                    const QSignalBlocker block(m_space);
                    m_space->setCurrentIndex(m_space->findData(int(space)));
                });
        connect(m_session, &Session::blendChanged, this, &TimelineDock::onBlendChanged);
        connect(m_session, &Session::selectedJointChanged, this, &TimelineDock::refreshKeyTrack);
        const QSignalBlocker block(m_space);
        m_space->setCurrentIndex(m_space->findData(int(m_session->interpolationSpace())));
    }
    onClipsChanged();
    onPlayingChanged();
}

void TimelineDock::onClipsChanged() {
    m_updating = true;
    m_clips->clear();
    if (m_session) {
        for (const Clip& clip : m_session->document()->clips()) {
            const core::Animation& a = *clip.animation;
            m_clips->addItem(
                tr("%1 · %2 keys").arg(QString::fromStdString(a.name())).arg(a.frameCount()));
            m_clips->setItemData(m_clips->count() - 1,
                                 tr("%1\n%2 keys (%3 keys/s), %4 s looping, %5 s once%6")
                                     .arg(QDir::toNativeSeparators(clip.path))
                                     .arg(a.frameCount())
                                     .arg(static_cast<double>(a.keyRate()))
                                     .arg(a.duration(true), 0, 'f', 3)
                                     .arg(a.duration(false), 0, 'f', 3)
                                     .arg(a.hasScale() ? tr("; animates scale") : QString()),
                                 Qt::ToolTipRole);
        }
    }
    if (m_clips->count() == 0) m_clips->setPlaceholderText(tr("no clip: bind pose"));
    m_updating = false;
    refreshBlendClips();
    onCurrentClipChanged();
}

void TimelineDock::onCurrentClipChanged() {
    m_updating = true;
    m_clips->setCurrentIndex(m_session ? m_session->currentClip() : -1);
    m_updating = false;
    onBlendChanged();
    updateSliderRange();
    updateEnabled();
    onTimeChanged();
}

TimelineDock::SliderScale TimelineDock::sliderScale(double duration, float keyRate) {
    // The counts come from file data (a clip's duration and key rate), so they are computed
    // in double and bounded before they become ints.
    const double keys = duration * double(keyRate);
    SliderScale s;
    if (!(std::isfinite(keys) && keys > 0.0)) return s;
    const double steps = std::min(std::round(keys * kStepsPerKey), kMaxSliderSteps);
    s.steps = static_cast<int>(steps);
    s.stepsPerSecond = steps / duration;
    s.stepsPerKey = steps / keys;
    return s;
}

void TimelineDock::updateSliderRange() {
    const core::Animation* a = m_session ? m_session->currentAnimation() : nullptr;
    const QSignalBlocker block(m_slider);
    if (!a) {
        m_slider->setRange(0, 0);
        refreshKeyTrack();
        return;
    }
    const SliderScale scale = sliderScale(m_session->duration(), a->keyRate());
    m_stepsPerSecond = scale.stepsPerSecond;
    m_slider->setRange(0, scale.steps);
    const double keys = m_session->duration() * a->keyRate();
    const double width = std::max(1, m_slider->width());
    const double keysPerTick = std::max(1.0, std::ceil(keys * kMinTickSpacingPx / width));
    m_slider->setTickInterval(static_cast<int>(
        std::clamp(keysPerTick * scale.stepsPerKey, 1.0, std::max(double(scale.steps), 1.0))));
    m_slider->setSingleStep(std::max(1, static_cast<int>(scale.stepsPerKey / 10.0)));
    m_slider->setPageStep(std::max(1, static_cast<int>(scale.stepsPerKey)));
    refreshKeyTrack();
    onTimeChanged();
}

void TimelineDock::refreshKeyTrack() {
    const core::Animation* a = m_session ? m_session->currentAnimation() : nullptr;
    const int joint = m_session ? m_session->selectedJoint() : -1;
    if (!a || joint < 0 || joint >= a->jointCount())
        return m_keyTrack->clearKeys(a ? tr("Select a joint to see its keys in this clip")
                                       : tr("No clip"));
    m_keyTrack->setKeys(
        core::jointKeys(*a, joint), m_stepsPerSecond,
        QString::fromStdString(m_session->document()->character()->skeleton.name(joint)));
}

void TimelineDock::onTimeChanged() {
    const core::Animation* a = m_session ? m_session->currentAnimation() : nullptr;
    if (!a) {
        m_timeLabel->setText(tr("no clip"));
        m_keyLabel->setText(m_session && m_session->document()->hasCharacter() ? tr("bind pose")
                                                                               : QString());
        m_keySpin->setVisible(false);
        return;
    }
    m_keySpin->setVisible(true);
    m_keySpin->setRange(0, a->frameCount() - 1);
    if (!m_keySpin->hasFocus()) {  // while the user types, playback must not overwrite it
        const QSignalBlocker block(m_keySpin);
        m_keySpin->setValue(m_session->keyInterval().current);
    }
    const double t = m_session->time();
    {
        const QSignalBlocker block(m_slider);
        const double step = std::round(t * m_stepsPerSecond);
        m_slider->setValue(static_cast<int>(
            std::isfinite(step) ? std::clamp(step, 0.0, double(m_slider->maximum())) : 0.0));
    }
    m_keyTrack->setTime(t);
    m_timeLabel->setText(tr("%1 / %2 s").arg(t, 6, 'f', 3).arg(m_session->duration(), 0, 'f', 3));
    const core::KeyInterval key = m_session->keyInterval();
    const bool nearest = m_session->interpolation() == core::Interpolation::Nearest;
    if (key.ratio == 0.0f || nearest)
        m_keyLabel->setText(tr("/ %1").arg(a->frameCount() - 1));
    else
        m_keyLabel->setText(tr("→ %1  (%2)").arg(key.next).arg(key.ratio, 0, 'f', 2));
}

void TimelineDock::onPlayingChanged() {
    const bool playing = m_session && m_session->isPlaying();
    m_play->setText(playing ? tr("Pause") : tr("Play"));
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setToolTip(QStringLiteral("%1 (%2)").arg(
        m_play->text(), m_play->shortcut().toString(QKeySequence::NativeText)));
}

void TimelineDock::onSliderMoved(int value) {
    const core::Animation* a = m_session ? m_session->currentAnimation() : nullptr;
    if (!a) return;
    if (m_stepsPerSecond > 0.0) m_session->setTime(value / m_stepsPerSecond);
}

void TimelineDock::updateEnabled() {
    const bool hasClip = m_session && m_session->currentAnimation();
    for (QAction* action : playbackActions()) action->setEnabled(hasClip);
    m_slider->setEnabled(hasClip);
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_speed, m_loop, m_interpolation, m_space, m_blendClip})
        w->setEnabled(hasClip);
    m_clips->setEnabled(m_session && !m_session->document()->clips().empty());
}

}  // namespace ui
