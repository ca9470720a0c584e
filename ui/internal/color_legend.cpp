#include "ui/internal/color_legend.h"

#include <QLinearGradient>
#include <QPainter>
#include <algorithm>

namespace ui {

namespace {

constexpr int kMargin = 4;
constexpr int kBarHeight = 16;
constexpr int kRampStops = 32;
constexpr int kSwatchSize = 14;

}  // namespace

ColorLegend::ColorLegend(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColorLegend::setRamp(std::function<QColor(float)> color, std::vector<Tick> ticks,
                          std::vector<Swatch> extras) {
    m_color = std::move(color);
    m_ticks = std::move(ticks);
    m_swatches = std::move(extras);
    updateGeometry();
    update();
}

void ColorLegend::setSwatches(std::vector<Swatch> swatches) {
    m_color = nullptr;
    m_ticks.clear();
    m_swatches = std::move(swatches);
    updateGeometry();
    update();
}

void ColorLegend::clear() {
    setSwatches({});
}

QStringList ColorLegend::labels() const {
    QStringList out;
    for (const Tick& t : m_ticks) out << t.label;
    for (const Swatch& s : m_swatches) out << s.label;
    return out;
}

int ColorLegend::rampHeight() const {
    return m_color ? kBarHeight + fontMetrics().height() + 2 * kMargin : 0;
}

int ColorLegend::swatchRowHeight() const {
    return std::max(kSwatchSize, fontMetrics().height()) + 2;
}

QSize ColorLegend::sizeHint() const {
    const int rows = static_cast<int>(m_swatches.size());
    return {160, rampHeight() + rows * swatchRowHeight() + kMargin};
}

void ColorLegend::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing, false);
    int top = 0;
    if (m_color) {
        paintRamp(painter, kMargin);
        top = rampHeight();
    }
    paintSwatches(painter, m_swatches, top);
}

void ColorLegend::paintRamp(QPainter& painter, int top) const {
    const int left = kMargin + fontMetrics().horizontalAdvance(QStringLiteral("0.0")) / 2;
    const int right =
        width() - kMargin - fontMetrics().horizontalAdvance(QStringLiteral("1e-2")) / 2;
    const QRect bar(left, top, std::max(1, right - left), kBarHeight);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= kRampStops; ++i) {
        const float t = static_cast<float>(i) / kRampStops;
        gradient.setColorAt(t, m_color(t));
    }
    painter.fillRect(bar, gradient);
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawRect(bar.adjusted(0, 0, -1, -1));
    painter.setPen(palette().color(QPalette::WindowText));
    const QFontMetrics fm = fontMetrics();
    for (const Tick& tick : m_ticks) {
        const int x =
            bar.left() + static_cast<int>(tick.position * static_cast<float>(bar.width() - 1));
        painter.drawLine(x, bar.bottom() + 1, x, bar.bottom() + 3);
        const int w = fm.horizontalAdvance(tick.label);
        const int textX = std::clamp(x - w / 2, 0, std::max(0, width() - w));
        painter.drawText(textX, bar.bottom() + 3 + fm.ascent(), tick.label);
    }
}

void ColorLegend::paintSwatches(QPainter& painter, const std::vector<Swatch>& swatches,
                                int top) const {
    const QFontMetrics fm = fontMetrics();
    const int row = swatchRowHeight();
    for (size_t i = 0; i < swatches.size(); ++i) {
        const int y = top + static_cast<int>(i) * row;
        const QRect box(kMargin, y + (row - kSwatchSize) / 2, kSwatchSize, kSwatchSize);
        painter.fillRect(box, swatches[i].color);
        painter.setPen(palette().color(QPalette::Mid));
        painter.drawRect(box.adjusted(0, 0, -1, -1));
        painter.setPen(palette().color(QPalette::WindowText));
        const QString text =
            fm.elidedText(swatches[i].label, Qt::ElideRight, width() - box.right() - 2 * kMargin);
        painter.drawText(box.right() + 2 * kMargin, y + (row + fm.ascent() - fm.descent()) / 2,
                         text);
    }
}

}  // namespace ui
