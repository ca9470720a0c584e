#pragma once
// The timeline's one-row dope sheet: the selected joint's keys in the current clip
// (core::jointKeys) drawn under the time slider, each at the slider position of its time,
// as a diamond (filled where the key moves the joint, hollow where it holds), with the
// current time as a line. Clicking a key goes to its time. Reads nothing itself: the
// timeline dock gives it the keys and the time.

#include <QString>
#include <QWidget>
#include <vector>

#include "core/analysis/joint_keys.h"

class QSlider;

namespace ui::internal {

class KeyTrack : public QWidget {
    Q_OBJECT
public:
    // `slider` is the time slider it aligns with (it must outlive the track).
    explicit KeyTrack(const QSlider* slider, QWidget* parent = nullptr);

    // Shows `keys` of joint `jointName`; `stepsPerSecond` converts a time to a slider value.
    void setKeys(std::vector<core::JointKey> keys, double stepsPerSecond, const QString& jointName);
    // No keys; `why` is the tooltip ("select a joint…").
    void clearKeys(const QString& why);
    void setTime(double seconds);

    const std::vector<core::JointKey>& keys() const { return m_keys; }
    // The x (this widget's pixels) where time `seconds` sits on the slider.
    int xForTime(double seconds) const;
    QSize sizeHint() const override { return {120, kHeight}; }
    QSize minimumSizeHint() const override { return {40, kHeight}; }

signals:
    void keyClicked(double seconds);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    // Where the slider's values sit in this widget: x = left + span * (value - min) / range,
    // from the slider's style once per paint (not once per key).
    struct Placement {
        int left = 0;
        int span = 1;
        int minimum = 0;
        int maximum = 0;
    };
    Placement placement() const;
    int xForTime(double seconds, const Placement& placement) const;

    static constexpr int kHeight = 14;
    static constexpr int kHitPx = 5;  // how near a click must be to a key

    const QSlider* m_slider;
    std::vector<core::JointKey> m_keys;
    double m_stepsPerSecond = 0.0;
    double m_time = 0.0;
};

}  // namespace ui::internal
