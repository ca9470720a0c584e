#include "render/joint_labels.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <utility>

namespace render {
namespace {

constexpr qreal kHaloPx = 1.6;    // dark outline around each glyph
constexpr qreal kOffsetX = 7.0;   // the label's left edge, right of the joint
constexpr qreal kOffsetY = -5.0;  // its middle, above the joint
const QColor kTextColor(232, 234, 238);
const QColor kSelectedColor(255, 150, 90);  // the skeleton's highlight, lightened
const QColor kHaloColor(8, 9, 12, 215);

}  // namespace

JointLabels::JointLabels() {
    m_font.setPixelSize(11);
}

void JointLabels::setNames(std::vector<QString> names) {
    m_names = std::move(names);
    m_cache.assign(m_names.size(), Cached{});
}

void JointLabels::setFont(const QFont& font) {
    m_font = font;
    m_cache.assign(m_names.size(), Cached{});
}

QImage JointLabels::render(const QString& text, bool selected, qreal dpr) const {
    QFont font = m_font;
    font.setBold(selected);
    const QFontMetricsF metrics(font);
    const QSizeF size(metrics.horizontalAdvance(text) + 2 * kHaloPx + 2,
                      metrics.height() + 2 * kHaloPx);
    QImage image((size * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(dpr);
    image.fill(Qt::transparent);
    QPainterPath path;
    path.addText(QPointF(kHaloPx + 1, kHaloPx + metrics.ascent()), font, text);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.strokePath(path,
                       QPen(kHaloColor, 2 * kHaloPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.fillPath(path, selected ? kSelectedColor : kTextColor);
    return image;
}

QImage JointLabels::label(int joint, bool selected, qreal dpr) {
    if (joint < 0 || joint >= count()) return {};
    if (dpr != m_dpr) {
        m_cache.assign(m_names.size(), Cached{});
        m_dpr = dpr;
    }
    Cached& cached = m_cache[size_t(joint)];
    QImage& image = selected ? cached.bold : cached.normal;
    if (image.isNull()) {
        const QString& name = m_names[size_t(joint)];
        image = render(name.isEmpty() ? QStringLiteral("#%1").arg(joint) : name, selected, dpr);
    }
    return image;
}

void JointLabels::paint(QPainter& painter, std::span<const glm::vec3> positions, int selected,
                        qreal dpr) {
    const int n = std::min(count(), static_cast<int>(positions.size()));
    auto draw = [&](int joint, bool bold) {
        const glm::vec3& p = positions[size_t(joint)];
        if (!(p.z >= 0.0f && p.z <= 1.0f)) return;  // behind the eye (or beyond the far plane)
        const QImage image = label(joint, bold, dpr);
        const qreal h = image.height() / image.devicePixelRatio();
        painter.drawImage(QPointF(std::round(p.x + kOffsetX), std::round(p.y + kOffsetY - h / 2)),
                          image);
    };
    for (int j = 0; j < n; ++j)
        if (j != selected) draw(j, false);
    if (selected >= 0 && selected < n) draw(selected, true);  // last: on top of the others
}

}  // namespace render
