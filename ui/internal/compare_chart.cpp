#include "ui/internal/compare_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPen>
#include <QValueAxis>
#include <algorithm>

namespace ui::internal {

namespace {

const QColor kMaxColor(0xd62728);  // tab10 red and blue, as the benchmark chart's palette
const QColor kRmsColor(0x1f77b4);
const QColor kThresholdColor(0x7f7f7f);
const QColor kTimeColor(0xff7f0e);

// Qt Charts' text font engines must not be the ones QPainter used on the viewport's OpenGL
// surface (see benchmark_chart.cpp: a crash at exit otherwise); a style strategy nothing
// else asks for gives the chart fonts of their own.
QFont chartFont(QFont font, qreal scale = 1.0) {
    font.setStyleStrategy(QFont::PreferQuality);
    if (scale != 1.0) font.setPointSizeF(font.pointSizeF() * scale);
    return font;
}

QLineSeries* lineSeries(const QString& name, const QColor& color, Qt::PenStyle style, qreal width) {
    auto* series = new QLineSeries;
    series->setName(name);
    QPen pen(color);
    pen.setWidthF(width);
    pen.setStyle(style);
    series->setPen(pen);
    return series;
}

}  // namespace

CompareChart::CompareChart(QWidget* parent)
    : QChartView(parent),
      m_max(lineSeries(tr("max"), kMaxColor, Qt::SolidLine, 2.0)),
      m_rms(lineSeries(tr("RMS"), kRmsColor, Qt::SolidLine, 2.0)),
      m_threshold(lineSeries(tr("threshold"), kThresholdColor, Qt::DashLine, 1.0)),
      m_time(lineSeries(tr("now"), kTimeColor, Qt::SolidLine, 1.5)),
      m_seconds(new QValueAxis),
      m_millimetres(new QValueAxis) {
    setObjectName(QStringLiteral("compareChart"));
    setRenderHint(QPainter::Antialiasing);
    setToolTip(tr("Click to go to that time"));
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setBackgroundRoundness(0);
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->legend()->setAlignment(Qt::AlignTop);
    chart->legend()->setFont(chartFont(font(), 0.9));
    chart->setTitleFont(chartFont(font(), 0.9));
    for (QLineSeries* series : {m_max, m_rms, m_threshold, m_time}) chart->addSeries(series);
    m_seconds->setTitleText(tr("s"));
    m_seconds->setLabelFormat(QStringLiteral("%.3g"));
    m_millimetres->setTitleText(tr("mm"));
    m_millimetres->setLabelFormat(QStringLiteral("%.3g"));
    for (QValueAxis* axis : {m_seconds, m_millimetres}) {
        axis->setLabelsFont(chartFont(font(), 0.85));
        axis->setTitleFont(chartFont(font(), 0.85));
    }
    chart->addAxis(m_seconds, Qt::AlignBottom);
    chart->addAxis(m_millimetres, Qt::AlignLeft);
    for (QLineSeries* series : {m_max, m_rms, m_threshold, m_time}) {
        series->attachAxis(m_seconds);
        series->attachAxis(m_millimetres);
    }
    // The time line needs no legend entry: it is the orange line that moves.
    for (QLegendMarker* marker : chart->legend()->markers(m_time)) marker->setVisible(false);
    setChart(chart);           // the view owns it
    setMinimumSize(220, 190);  // smaller, Qt Charts elides the axis labels
    setPoints({}, 0.0);
}

void CompareChart::setPoints(const std::vector<core::ScanPoint>& points, double duration) {
    m_duration = duration;
    QList<QPointF> maxima;
    QList<QPointF> rms;
    double highest = 0.0;
    for (const core::ScanPoint& p : points) {
        const double maxMm = p.stats.maxDistance * 1000.0;
        maxima.append({p.time, maxMm});
        rms.append({p.time, p.stats.rmsDistance * 1000.0});
        highest = std::max(highest, maxMm);
    }
    m_max->replace(maxima);
    m_rms->replace(rms);
    // Nice ticks (0, 0.2, … 1.0 for a 0.967 s clip): "%.1f" labels of ticks at thirds or
    // quarters would name times they are not at.
    m_seconds->setRange(0.0, duration > 0.0 ? duration : 1.0);
    m_seconds->applyNiceNumbers();
    const double top = std::max(highest, m_thresholdMm);
    m_millimetres->setRange(0.0, top > 0.0 ? top * 1.08 : 1.0);
    if (top > 0.0) m_millimetres->applyNiceNumbers();
    chart()->setTitle(points.empty() ? tr("Scan clip to plot the whole clip") : QString());
    updateThresholdLine();
    updateTimeLine();
}

void CompareChart::setThresholdMm(double mm) {
    m_thresholdMm = mm;
    updateThresholdLine();
}

void CompareChart::setCurrentTime(double seconds) {
    m_currentTime = seconds;
    updateTimeLine();
}

void CompareChart::updateThresholdLine() {
    m_threshold->replace({{0.0, m_thresholdMm}, {m_seconds->max(), m_thresholdMm}});
}

void CompareChart::updateTimeLine() {
    if (m_max->count() == 0) {
        m_time->clear();
        return;
    }
    m_time->replace({{m_currentTime, 0.0}, {m_currentTime, m_millimetres->max()}});
}

QPoint CompareChart::positionOfTime(double seconds) const {
    const QRectF plot = chart()->plotArea();
    const QPointF inChart = chart()->mapToPosition({seconds, 0.0}, m_max);
    const QPointF scene = chart()->mapToScene(QPointF(inChart.x(), plot.center().y()));
    return mapFromScene(scene);
}

void CompareChart::mousePressEvent(QMouseEvent* event) {
    const QPointF inChart = chart()->mapFromScene(mapToScene(event->position().toPoint()));
    if (event->button() != Qt::LeftButton || m_max->count() == 0 ||
        !chart()->plotArea().contains(inChart))
        return QChartView::mousePressEvent(event);
    const double seconds = std::clamp(chart()->mapToValue(inChart, m_max).x(), 0.0, m_duration);
    emit timeClicked(seconds);
    event->accept();
}

}  // namespace ui::internal
