#pragma once
// The Curves dock's chart: one joint's core::JointCurves over the clip, as one of
//  - Angle: the local rotation angle from the rest rotation with the clip's own
//    interpolation (a line), the stored keys (dots), and the slerp / nlerp / nearest
//    overlays (each shown on request);
//  - Components: the clip's interpolated quaternion, w x y z, with the keys as stored (signs
//    included: a sign flip shows as a jump of all four);
//  - Translation: the local translation x y z with its keys.
// In every view the suspicious keys are marked along the top of the plot, sign flips as
// red triangles and angular-speed jumps as purple diamonds, in two rows (legend entries;
// hovering one says which keys and what was found), and a vertical line marks the current
// time.
// Clicking or dragging in the plot emits timeClicked() with the time under the mouse.

#include <QChartView>
#include <QPoint>
#include <QString>
#include <vector>

#include "core/analysis/joint_curves.h"

class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QXYSeries;

namespace ui::internal {

class CurvesChart : public QChartView {
    Q_OBJECT
public:
    enum class Quantity { Angle, Components, Translation };
    enum class Overlay { Slerp, Nlerp, Nearest };

    explicit CurvesChart(QWidget* parent = nullptr);

    // Plots `curves` over [0, duration] seconds (duration <= 0: one second). `interpolation`
    // names the clip's own rotation interpolation in the legend ("linear", "step", …).
    void setCurves(const core::JointCurves& curves, double duration, const QString& interpolation);
    void setQuantity(Quantity quantity);
    Quantity quantity() const { return m_quantity; }
    // Overlays belong to the Angle view; they start hidden.
    void setOverlayShown(Overlay overlay, bool shown);
    bool isOverlayShown(Overlay overlay) const;
    // Moves the current-time line (clamped to the plotted range).
    void setCurrentTime(double seconds);
    double currentTime() const { return m_time; }

    // A series by object name: "clipAngle", "slerpAngle", "nlerpAngle", "nearestAngle",
    // "angleKeys", "componentW" … "componentZ", "componentKeys", "translationX" …
    // "translationZ", "translationKeys", "signFlips", "speedJumps", "timeLine"; nullptr for
    // another name.
    QXYSeries* series(const QString& name) const;
    // The value-axis range shown (x: seconds; y: the quantity's unit).
    QPointF xRange() const;
    QPointF yRange() const;
    int valueTickCount() const;
    // The widget position of (seconds, value) in the plot, for tests that click.
    QPoint positionOf(double seconds, double value) const;
    // The tooltip the mouse at `position` (viewport coordinates) shows: what a marker found
    // (which keys, the stored path or the speed) or a key's time and value; empty elsewhere.
    QString tipAt(const QPoint& position) const;

signals:
    void timeClicked(double seconds);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void addSeries();
    QLineSeries* addLine(const QString& name, const QString& title, const QColor& color,
                         qreal width, Qt::PenStyle style = Qt::SolidLine);
    QScatterSeries* addDots(const QString& name, const QString& title, const QColor& color,
                            int shape, qreal size);
    void fillAngle(const core::JointCurves& curves);
    void fillComponents(const core::JointCurves& curves);
    void fillTranslation(const core::JointCurves& curves);
    void updateVisibility();
    void fitDots();
    void fitValueAxis();
    void placeMarkers();
    void updateTimeLine();
    bool emitTimeAt(const QPoint& position);
    double markerRow(core::CurveMarker::Kind kind) const;
    double plotHeight() const;
    void onPlotAreaChanged();
    static QString markerText(const core::CurveMarker& marker);

    QValueAxis* m_timeAxis;
    QValueAxis* m_valueAxis;
    std::vector<QXYSeries*> m_series;  // every series, for lookups and fitting
    QLineSeries* m_timeLine = nullptr;
    QScatterSeries* m_signFlips = nullptr;
    QScatterSeries* m_speedJumps = nullptr;
    core::JointCurves m_curves;
    Quantity m_quantity = Quantity::Angle;
    bool m_overlays[3] = {false, false, false};
    double m_duration = 1.0;
    double m_time = 0.0;
    bool m_refitting = false;
};

}  // namespace ui::internal
