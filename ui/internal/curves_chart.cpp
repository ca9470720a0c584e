#include "ui/internal/curves_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineF>
#include <QLineSeries>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QToolTip>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ui::internal {

namespace {

using Quantity = CurvesChart::Quantity;
constexpr int kAlways = -1;  // the "quantity" of the markers and the time line
const char* const kQuantity = "quantity";
const char* const kOverlay = "overlay";

// As BenchmarkChart's chartFont() (benchmark_chart.cpp says why): a style strategy nothing
// else uses gives the chart's text font engines of its own, apart from the viewport's.
QFont chartFont(QFont font, qreal scale = 1.0) {
    font.setStyleStrategy(QFont::PreferQuality);
    if (scale != 1.0) font.setPointSizeF(font.pointSizeF() * scale);
    return font;
}

const QColor kClip(0x1f77b4);
const QColor kComponent[4] = {QColor(0x303030), QColor(0xd62728), QColor(0x2ca02c),
                              QColor(0x1f77b4)};
const QColor kSignFlip(0xd62728);
const QColor kSpeedJump(0x9467bd);

QPointF point(double x, double y) {
    return {x, y};
}

constexpr double kTargetIntervals = 6.0;     // value-axis grid lines wanted, at most about
constexpr double kPixelsPerInterval = 30.0;  // fewer where the plot is short
constexpr double kFlipRowPx = 10.0;          // marker rows, pixels below the plot's top
constexpr double kJumpRowPx = 25.0;
constexpr double kMarkerRoomPx = 34.0;
constexpr qreal kLargestDot = 7.0;  // key dots, pixels; smaller where keys crowd
constexpr qreal kSmallestDot = 3.0;
constexpr qreal kTipRadius = 7.0;  // pixels from a marker or key dot that show its tooltip

// A round step at least `raw`: 1, 2, 2.5 or 5 times a power of ten; for angles of 10
// degrees and more, 15, 30, 45, 90 or 180 (divisions of the half turn).
double niceStep(double raw, bool degrees) {
    if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
    if (degrees && raw >= 10.0)
        for (double s : {15.0, 30.0, 45.0, 90.0, 180.0})
            if (s >= raw) return s;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (m * magnitude >= raw * (1.0 - 1e-9)) return m * magnitude;
    return 10.0 * magnitude;
}

// Decimals that tell the ticks of `step` apart (2.5 steps need one more).
int decimalsFor(double step) {
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
    const int decimals =
        int(std::ceil(-std::log10(step) - 1e-9)) + (std::abs(mantissa - 2.5) < 1e-6 ? 1 : 0);
    return std::clamp(decimals, 0, 6);
}

}  // namespace

CurvesChart::CurvesChart(QWidget* parent)
    : QChartView(parent), m_timeAxis(new QValueAxis), m_valueAxis(new QValueAxis) {
    setObjectName(QStringLiteral("curvesChart"));
    setRenderHint(QPainter::Antialiasing);
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);  // follows the timeline: no lag
    chart->setBackgroundRoundness(0);
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->legend()->setFont(chartFont(font(), 0.9));
    m_timeAxis->setTitleText(tr("time (s)"));
    m_timeAxis->setLabelFormat(QStringLiteral("%.2f"));
    for (QValueAxis* axis : {m_timeAxis, m_valueAxis}) {
        axis->setLabelsFont(chartFont(font(), 0.85));
        axis->setTitleFont(chartFont(font(), 0.9));
    }
    chart->addAxis(m_timeAxis, Qt::AlignBottom);
    chart->addAxis(m_valueAxis, Qt::AlignLeft);
    setChart(chart);  // the view owns it
    addSeries();
    // Key dots as large as the key spacing allows (100 keys made a bead chain over the
    // curve); the axis ticks and the marker rows depend on the plot's height.
    connect(chart, &QChart::plotAreaChanged, this, &CurvesChart::onPlotAreaChanged);
    setMinimumSize(320, 200);
    setCurves({}, 1.0, {});
}

void CurvesChart::addSeries() {
    // Angle: the clip's own curve on top of the overlays (added last, drawn last).
    addLine(QStringLiteral("slerpAngle"), tr("slerp"), QColor(0x2ca02c), 1.5, Qt::DashLine)
        ->setProperty(kOverlay, int(Overlay::Slerp));
    addLine(QStringLiteral("nlerpAngle"), tr("nlerp"), QColor(0xff7f0e), 1.5, Qt::DotLine)
        ->setProperty(kOverlay, int(Overlay::Nlerp));
    addLine(QStringLiteral("nearestAngle"), tr("nearest"), QColor(0x7f7f7f), 1.2)
        ->setProperty(kOverlay, int(Overlay::Nearest));
    addLine(QStringLiteral("clipAngle"), tr("clip"), kClip, 2.2);
    addDots(QStringLiteral("angleKeys"), tr("keys"), kClip.darker(140),
            QScatterSeries::MarkerShapeCircle, 6);
    for (QXYSeries* s : m_series) s->setProperty(kQuantity, int(Quantity::Angle));
    const QString axes[4] = {QStringLiteral("W"), QStringLiteral("X"), QStringLiteral("Y"),
                             QStringLiteral("Z")};
    for (int c = 0; c < 4; ++c)
        addLine(QStringLiteral("component") + axes[c], axes[c].toLower(), kComponent[c], 1.8)
            ->setProperty(kQuantity, int(Quantity::Components));
    addDots(QStringLiteral("componentKeys"), tr("keys (as stored)"), QColor(0x505050),
            QScatterSeries::MarkerShapeCircle, 5)
        ->setProperty(kQuantity, int(Quantity::Components));
    for (int c = 1; c < 4; ++c)
        addLine(QStringLiteral("translation") + axes[c], axes[c].toLower(), kComponent[c], 1.8)
            ->setProperty(kQuantity, int(Quantity::Translation));
    addDots(QStringLiteral("translationKeys"), tr("keys"), QColor(0x505050),
            QScatterSeries::MarkerShapeCircle, 5)
        ->setProperty(kQuantity, int(Quantity::Translation));

    m_signFlips = addDots(QStringLiteral("signFlips"), tr("sign flip"), kSignFlip,
                          QScatterSeries::MarkerShapeTriangle, 13);
    m_speedJumps = addDots(QStringLiteral("speedJumps"), tr("speed jump"), kSpeedJump,
                           QScatterSeries::MarkerShapeRotatedRectangle, 12);
    m_timeLine =
        addLine(QStringLiteral("timeLine"), tr("now"), QColor(0xe03030), 1.5, Qt::DashLine);
    for (QXYSeries* s :
         {static_cast<QXYSeries*>(m_signFlips), static_cast<QXYSeries*>(m_speedJumps),
          static_cast<QXYSeries*>(m_timeLine)})
        s->setProperty(kQuantity, kAlways);
}

QLineSeries* CurvesChart::addLine(const QString& name, const QString& title, const QColor& color,
                                  qreal width, Qt::PenStyle style) {
    auto* s = new QLineSeries;
    s->setObjectName(name);
    s->setName(title);
    QPen pen(color, width, style);
    pen.setCapStyle(Qt::FlatCap);
    s->setPen(pen);
    chart()->addSeries(s);
    s->attachAxis(m_timeAxis);
    s->attachAxis(m_valueAxis);
    m_series.push_back(s);
    return s;
}

QScatterSeries* CurvesChart::addDots(const QString& name, const QString& title, const QColor& color,
                                     int shape, qreal size) {
    auto* s = new QScatterSeries;
    s->setObjectName(name);
    s->setName(title);
    s->setMarkerShape(QScatterSeries::MarkerShape(shape));
    s->setMarkerSize(size);
    // Key dots are hollow (the curve shows through); markers are filled.
    const bool key = name.endsWith(QLatin1String("Keys"));
    s->setColor(key ? QColor(Qt::white) : color);
    s->setBorderColor(key ? color : color.darker(150));
    s->setPen(QPen(s->borderColor(), key ? 1.3 : 1.0));
    chart()->addSeries(s);
    s->attachAxis(m_timeAxis);
    s->attachAxis(m_valueAxis);
    m_series.push_back(s);
    return s;
}

QXYSeries* CurvesChart::series(const QString& name) const {
    for (QXYSeries* s : m_series)
        if (s->objectName() == name) return s;
    return nullptr;
}

void CurvesChart::setCurves(const core::JointCurves& curves, double duration,
                            const QString& interpolation) {
    m_curves = curves;
    m_duration = duration > 0.0 && std::isfinite(duration) ? duration : 1.0;
    series(QStringLiteral("clipAngle"))
        ->setName(interpolation.isEmpty() ? tr("clip") : tr("clip (%1)").arg(interpolation));
    fillAngle(curves);
    fillComponents(curves);
    fillTranslation(curves);
    m_timeAxis->setRange(0.0, m_duration);
    // Ticks at round times from 0 (five evenly spaced ones put 0.24, 0.48, … on a 0.967 s clip).
    const double step = niceStep(m_duration / 8.0, false);
    m_timeAxis->setTickType(QValueAxis::TicksDynamic);
    m_timeAxis->setTickAnchor(0.0);
    m_timeAxis->setTickInterval(step);
    m_timeAxis->setLabelFormat(QStringLiteral("%.%1f").arg(decimalsFor(step)));
    fitValueAxis();
    placeMarkers();
    updateTimeLine();
    fitDots();
}

void CurvesChart::fitDots() {
    const qreal width =
        chart()->plotArea().width() > 0 ? chart()->plotArea().width() : qreal(this->width());
    auto fit = [width](QXYSeries* s, qsizetype perKey, qsizetype count) {
        const qsizetype keys = std::max<qsizetype>(1, count / std::max<qsizetype>(1, perKey));
        static_cast<QScatterSeries*>(s)->setMarkerSize(
            std::clamp(0.45 * width / qreal(keys), kSmallestDot, kLargestDot));
    };
    for (const auto& [name, perKey] :
         {std::pair{"angleKeys", 1}, {"componentKeys", 4}, {"translationKeys", 3}}) {
        QXYSeries* s = series(QLatin1String(name));
        fit(s, perKey, s->count());
    }
}

void CurvesChart::fillAngle(const core::JointCurves& curves) {
    QList<QPointF> clip, slerp, nlerp, nearest, keys;
    for (const core::CurveSample& s : curves.samples) {
        clip << point(s.time, s.clipAngle);
        slerp << point(s.time, s.slerpAngle);
        nlerp << point(s.time, s.nlerpAngle);
        nearest << point(s.time, s.nearestAngle);
    }
    for (const core::CurveKey& k : curves.rotationKeys) keys << point(k.time, k.angleDegrees);
    series(QStringLiteral("clipAngle"))->replace(clip);
    series(QStringLiteral("slerpAngle"))->replace(slerp);
    series(QStringLiteral("nlerpAngle"))->replace(nlerp);
    series(QStringLiteral("nearestAngle"))->replace(nearest);
    series(QStringLiteral("angleKeys"))->replace(keys);
}

void CurvesChart::fillComponents(const core::JointCurves& curves) {
    QList<QPointF> lines[4], keys;
    for (const core::CurveSample& s : curves.samples) {
        const glm::dquat& q = s.clipRotation;
        lines[0] << point(s.time, q.w);
        lines[1] << point(s.time, q.x);
        lines[2] << point(s.time, q.y);
        lines[3] << point(s.time, q.z);
    }
    for (const core::CurveKey& k : curves.rotationKeys)
        keys << point(k.time, k.rotation.w) << point(k.time, k.rotation.x)
             << point(k.time, k.rotation.y) << point(k.time, k.rotation.z);
    const char* names[4] = {"componentW", "componentX", "componentY", "componentZ"};
    for (int c = 0; c < 4; ++c) series(QLatin1String(names[c]))->replace(lines[c]);
    series(QStringLiteral("componentKeys"))->replace(keys);
}

void CurvesChart::fillTranslation(const core::JointCurves& curves) {
    QList<QPointF> lines[3], keys;
    for (const core::CurveSample& s : curves.samples)
        for (int c = 0; c < 3; ++c) lines[c] << point(s.time, s.translation[c]);
    for (size_t k = 0; k < curves.translationKeys.size() && k < curves.translationKeyTimes.size();
         ++k)
        for (int c = 0; c < 3; ++c)
            keys << point(curves.translationKeyTimes[k], curves.translationKeys[k][c]);
    const char* names[3] = {"translationX", "translationY", "translationZ"};
    for (int c = 0; c < 3; ++c) series(QLatin1String(names[c]))->replace(lines[c]);
    series(QStringLiteral("translationKeys"))->replace(keys);
}

void CurvesChart::setQuantity(Quantity quantity) {
    if (quantity == m_quantity) return;
    m_quantity = quantity;
    fitValueAxis();
    placeMarkers();
    updateTimeLine();
}

void CurvesChart::setOverlayShown(Overlay overlay, bool shown) {
    m_overlays[int(overlay)] = shown;
    updateVisibility();
}

bool CurvesChart::isOverlayShown(Overlay overlay) const {
    return m_overlays[int(overlay)];
}

void CurvesChart::updateVisibility() {
    for (QXYSeries* s : m_series) {
        const int q = s->property(kQuantity).toInt();
        const QVariant overlay = s->property(kOverlay);
        bool shown = q == kAlways || q == int(m_quantity);
        if (shown && overlay.isValid()) shown = m_overlays[overlay.toInt()];
        if (shown && s != m_timeLine)
            shown = !s->points().isEmpty() || s == m_signFlips || s == m_speedJumps;
        s->setVisible(shown);
    }
    // The legend lists what is drawn; markers without any point and the time line stay out.
    for (QLegendMarker* marker : chart()->legend()->markers()) {
        const auto* s = static_cast<const QXYSeries*>(marker->series());
        marker->setVisible(s->isVisible() && s != m_timeLine && !s->points().isEmpty());
    }
}

void CurvesChart::fitValueAxis() {
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (QXYSeries* s : m_series) {
        if (s->property(kQuantity).toInt() != int(m_quantity)) continue;
        for (const QPointF& p : s->points()) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
    }
    if (lo > hi) lo = hi = 0.0;
    if (m_quantity == Quantity::Angle) lo = 0.0;  // angles from the rest rotation start at 0
    const double span = std::max(hi - lo, m_quantity == Quantity::Translation ? 0.01 : 1.0);
    if (m_quantity != Quantity::Angle) lo -= 0.05 * span;
    // Room above the curves for the two marker rows, in pixels (a short dock clipped them);
    // a little air without markers.
    const double headroom =
        m_curves.markers.empty() ? 0.04 : std::clamp(kMarkerRoomPx / plotHeight(), 0.12, 0.5);
    hi += headroom / (1.0 - headroom) * span;
    // Round to a step of its own (QValueAxis::applyNiceNumbers() took 0..205 degrees to
    // 0..400 with three ticks, flattening every curve into the lower half), with fewer
    // grid lines where the plot is short (their labels turned into "...").
    const double intervals = std::clamp(plotHeight() / kPixelsPerInterval, 2.0, kTargetIntervals);
    const double step = niceStep((hi - lo) / intervals, m_quantity == Quantity::Angle);
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
    m_valueAxis->setRange(lo, hi);
    m_valueAxis->setTickCount(int(std::lround((hi - lo) / step)) + 1);
    m_valueAxis->setTitleText(m_quantity == Quantity::Angle        ? tr("angle from rest (°)")
                              : m_quantity == Quantity::Components ? tr("quaternion component")
                                                                   : tr("translation (m)"));
    m_valueAxis->setLabelFormat(QStringLiteral("%.%1f").arg(decimalsFor(step)));
    updateVisibility();
}

void CurvesChart::placeMarkers() {
    // Along the top of the plot, whatever the quantity: the markers never hide a curve.
    QList<QPointF> flips, jumps;
    for (const core::CurveMarker& m : m_curves.markers)
        (m.kind == core::CurveMarker::Kind::SignFlip ? flips : jumps)
            << point(m.time, markerRow(m.kind));
    m_signFlips->replace(flips);
    m_speedJumps->replace(jumps);
    updateVisibility();
}

void CurvesChart::setCurrentTime(double seconds) {
    m_time = std::isfinite(seconds) ? seconds : 0.0;
    updateTimeLine();
}

void CurvesChart::updateTimeLine() {
    const double t = std::clamp(m_time, 0.0, m_duration);
    m_timeLine->replace({point(t, m_valueAxis->min()), point(t, m_valueAxis->max())});
}

QPointF CurvesChart::xRange() const {
    return {m_timeAxis->min(), m_timeAxis->max()};
}

QPointF CurvesChart::yRange() const {
    return {m_valueAxis->min(), m_valueAxis->max()};
}

int CurvesChart::valueTickCount() const {
    return m_valueAxis->tickCount();
}

QPoint CurvesChart::positionOf(double seconds, double value) const {
    const QPointF inChart = chart()->mapToPosition(QPointF(seconds, value), m_timeLine);
    return mapFromScene(chart()->mapToScene(inChart));
}

bool CurvesChart::emitTimeAt(const QPoint& position) {
    const QPointF inChart = chart()->mapFromScene(mapToScene(position));
    if (!chart()->plotArea().contains(inChart)) return false;
    const double t = chart()->mapToValue(inChart, m_timeLine).x();
    emit timeClicked(std::clamp(t, 0.0, m_duration));
    return true;
}

void CurvesChart::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && emitTimeAt(event->position().toPoint()))
        return event->accept();
    QChartView::mousePressEvent(event);
}

void CurvesChart::mouseMoveEvent(QMouseEvent* event) {
    // Dragging with the left button scrubs.
    if ((event->buttons() & Qt::LeftButton) && emitTimeAt(event->position().toPoint()))
        return event->accept();
    if (event->buttons() == Qt::NoButton) {
        const QString tip = tipAt(event->position().toPoint());
        if (tip.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(event->globalPosition().toPoint(), tip, this);
    }
    QChartView::mouseMoveEvent(event);
}

QString CurvesChart::markerText(const core::CurveMarker& m) {
    if (m.kind == core::CurveMarker::Kind::SignFlip)
        return tr("Sign flip: keys %1 → %2 (%3 s)\nTheir quaternions have a negative dot product: "
                  "the stored path turns %4°;\nslerp and nlerp take the short way.")
            .arg(m.key)
            .arg(m.key + 1)
            .arg(m.time, 0, 'f', 3)
            .arg(m.value, 0, 'f', 1);
    return tr("Angular-speed jump at key %1 (%2 s)\n%3 °/s after it")
        .arg(m.key)
        .arg(m.time, 0, 'f', 3)
        .arg(m.value, 0, 'f', 0);
}

QString CurvesChart::tipAt(const QPoint& position) const {
    // Looked up from the mouse position: QXYSeries::hovered did not fire for the markers
    // when tried (Qt 6.4, X11). Markers first (drawn on top), then key dots.
    auto near = [&](const QPointF& value) {
        return QLineF(positionOf(value.x(), value.y()), position).length() <= kTipRadius;
    };
    for (size_t i = 0; i < m_curves.markers.size(); ++i) {
        const core::CurveMarker& m = m_curves.markers[i];
        if (near({m.time, markerRow(m.kind)})) return markerText(m);
    }
    for (const char* name : {"angleKeys", "componentKeys", "translationKeys"}) {
        const QXYSeries* s = series(QLatin1String(name));
        if (!s->isVisible()) continue;
        for (const QPointF& p : s->points())
            if (near(p)) return tr("key at %1 s: %2").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 4);
    }
    return {};
}

double CurvesChart::markerRow(core::CurveMarker::Kind kind) const {
    // Two rows along the top, a fixed number of pixels down: a flip and a jump at the same
    // key both stay visible, and neither is cut by the plot's edge.
    const double perPixel = (m_valueAxis->max() - m_valueAxis->min()) / plotHeight();
    const double pixels = kind == core::CurveMarker::Kind::SignFlip ? kFlipRowPx : kJumpRowPx;
    return m_valueAxis->max() - pixels * perPixel;
}

double CurvesChart::plotHeight() const {
    // Before the first layout the plot area is empty: assume a typical dock.
    const qreal h = chart()->plotArea().height();
    return h > 20.0 ? double(h) : 200.0;
}

void CurvesChart::onPlotAreaChanged() {
    if (m_refitting) return;  // the refit itself may move the plot area (label widths)
    m_refitting = true;
    fitValueAxis();
    placeMarkers();
    updateTimeLine();
    fitDots();
    m_refitting = false;
}

}  // namespace ui::internal
