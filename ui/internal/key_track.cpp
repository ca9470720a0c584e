#include "ui/internal/key_track.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <cmath>

namespace ui::internal {

KeyTrack::KeyTrack(const QSlider* slider, QWidget* parent) : QWidget(parent), m_slider(slider) {
    setObjectName(QStringLiteral("keyTrack"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    clearKeys(tr("Select a joint to see its keys"));
}

void KeyTrack::setKeys(std::vector<core::JointKey> keys, double stepsPerSecond,
                       const QString& jointName) {
    m_keys = std::move(keys);
    m_stepsPerSecond = stepsPerSecond;
    int moving = 0;
    for (const core::JointKey& key : m_keys) moving += key.changes ? 1 : 0;
    setToolTip(
        m_keys.empty()
            ? tr("%1 is not animated by this clip (it keeps its rest transform)").arg(jointName)
            : tr("Keys of %1: %2, of which %3 move it (filled) and %4 hold (hollow). "
                 "Click one to go there.")
                  .arg(jointName)
                  .arg(m_keys.size())
                  .arg(moving)
                  .arg(static_cast<int>(m_keys.size()) - moving));
    update();
}

void KeyTrack::clearKeys(const QString& why) {
    m_keys.clear();
    setToolTip(why);
    update();
}

void KeyTrack::setTime(double seconds) {
    if (seconds == m_time) return;
    m_time = seconds;
    update();
}

KeyTrack::Placement KeyTrack::placement() const {
    // The slider's own geometry: where its style puts the handle's centre for each value.
    QStyleOptionSlider option;
    option.initFrom(m_slider);
    option.orientation = m_slider->orientation();
    option.minimum = m_slider->minimum();
    option.maximum = m_slider->maximum();
    option.tickPosition = m_slider->tickPosition();
    option.tickInterval = m_slider->tickInterval();
    option.subControls = QStyle::SC_SliderGroove | QStyle::SC_SliderHandle;
    const QStyle* style = m_slider->style();
    const QRect groove =
        style->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, m_slider);
    const QRect handle =
        style->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, m_slider);
    Placement p;
    p.left =
        mapFromGlobal(m_slider->mapToGlobal(QPoint(groove.left() + handle.width() / 2, 0))).x();
    p.span = std::max(1, groove.width() - handle.width());
    p.minimum = option.minimum;
    p.maximum = option.maximum;
    return p;
}

int KeyTrack::xForTime(double seconds, const Placement& p) const {
    const double step = std::round(seconds * m_stepsPerSecond);
    const int value = std::isfinite(step)
                          ? static_cast<int>(std::clamp(step, double(p.minimum), double(p.maximum)))
                          : 0;
    return p.left + QStyle::sliderPositionFromValue(p.minimum, p.maximum, value, p.span);
}

int KeyTrack::xForTime(double seconds) const {
    return xForTime(seconds, placement());
}

void KeyTrack::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QColor moving = palette().color(QPalette::Highlight);
    const QColor holding = palette().color(QPalette::PlaceholderText);
    const double y = height() / 2.0;
    const double r = (height() - 4) / 2.0;
    // Dense clips (a key every pixel or two) get ticks instead of diamonds.
    const bool dense = !m_keys.empty() && width() < static_cast<int>(m_keys.size()) * 2 * r;
    const Placement place = placement();
    for (const core::JointKey& key : m_keys) {
        const double x = xForTime(key.time, place) + 0.5;
        const QColor color = key.changes ? moving : holding;
        if (dense) {
            painter.setPen(QPen(color, 1.0));
            painter.drawLine(QPointF(x, y - r), QPointF(x, y + r));
            continue;
        }
        QPainterPath diamond;
        diamond.moveTo(x, y - r);
        diamond.lineTo(x + r, y);
        diamond.lineTo(x, y + r);
        diamond.lineTo(x - r, y);
        diamond.closeSubpath();
        painter.setPen(QPen(color, 1.2));
        painter.setBrush(key.changes ? QBrush(color) : Qt::NoBrush);
        painter.drawPath(diamond);
    }
    if (m_stepsPerSecond > 0.0) {
        const double x = xForTime(m_time, place) + 0.5;
        painter.setPen(QPen(palette().color(QPalette::Text), 1.0));
        painter.drawLine(QPointF(x, 0), QPointF(x, height()));
    }
}

void KeyTrack::mousePressEvent(QMouseEvent* event) {
    const core::JointKey* nearest = nullptr;
    int best = kHitPx + 1;
    const Placement place = placement();
    for (const core::JointKey& key : m_keys) {
        const int distance = std::abs(xForTime(key.time, place) - event->position().toPoint().x());
        if (distance < best) {
            best = distance;
            nearest = &key;
        }
    }
    if (nearest) emit keyClicked(nearest->time);
    event->accept();
}

}  // namespace ui::internal
