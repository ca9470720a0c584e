#pragma once
// The Compare dock's chart of a clip scan: the largest and the RMS distance between A and B
// (millimetres) over the clip's time, the threshold as a dashed line, and a vertical line
// at the current time. A click in the plot asks for that time (timeClicked), which the
// dock sends to the Session.

#include <QChartView>
#include <vector>

#include "core/analysis/clip_scan.h"

class QLineSeries;
class QValueAxis;

namespace ui::internal {

class CompareChart : public QChartView {
    Q_OBJECT
public:
    explicit CompareChart(QWidget* parent = nullptr);

    // Plots `points` over [0, duration] seconds (empty: the hint title, no curves).
    void setPoints(const std::vector<core::ScanPoint>& points, double duration);
    void setThresholdMm(double mm);
    // Moves the vertical time line (seconds).
    void setCurrentTime(double seconds);

    QLineSeries* maxSeries() const { return m_max; }
    QLineSeries* rmsSeries() const { return m_rms; }
    QLineSeries* timeLine() const { return m_time; }
    // Where time `seconds` is drawn, in this widget's coordinates (the middle of the plot
    // height): for tests that click the plot.
    QPoint positionOfTime(double seconds) const;

signals:
    void timeClicked(double seconds);

protected:
    void mousePressEvent(QMouseEvent* event) override;

private:
    void updateTimeLine();
    void updateThresholdLine();

    QLineSeries* m_max;
    QLineSeries* m_rms;
    QLineSeries* m_threshold;
    QLineSeries* m_time;
    QValueAxis* m_seconds;
    QValueAxis* m_millimetres;
    double m_duration = 0.0;
    double m_currentTime = 0.0;
    double m_thresholdMm = 0.0;
};

}  // namespace ui::internal
