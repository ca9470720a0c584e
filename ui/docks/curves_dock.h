#pragma once
// The selected joint's interpolation curves over the whole current clip
// (core::jointCurves, drawn by internal::CurvesChart): the local rotation angle with the
// clip's own interpolation and its keys, with slerp / nlerp / nearest overlays (check
// boxes); a switch to the quaternion's components or to the local translation; markers for
// quaternion sign flips and angular-speed jumps; a line at the current time. Clicking the
// chart seeks the timeline. Without a character, a clip or a selected joint it says so
// instead of showing an empty chart.
//
// The curves are computed when the joint or clip changes and the dock is visible (a hidden
// dock catches up when shown); the time line follows Session::timeChanged.

#include <QDockWidget>
#include <QPointer>

class QCheckBox;
class QComboBox;
class QLabel;
class QStackedWidget;

namespace ui {

class Session;
namespace internal {
class CurvesChart;
}

class CurvesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit CurvesDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    internal::CurvesChart* chart() const { return m_chart; }
    QComboBox* quantityCombo() const { return m_quantity; }
    QCheckBox* slerpCheck() const { return m_slerp; }
    QCheckBox* nlerpCheck() const { return m_nlerp; }
    QCheckBox* nearestCheck() const { return m_nearest; }
    // True while the chart is shown (else the message is).
    bool isChartShown() const;
    QString message() const;  // the message shown instead of the chart
    QString title() const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    QWidget* createControls();
    void rebuild();
    void showMessage(const QString& text);
    void onTimeChanged();

    QPointer<Session> m_session;
    QLabel* m_title = nullptr;
    QComboBox* m_quantity = nullptr;
    QCheckBox* m_slerp = nullptr;
    QCheckBox* m_nlerp = nullptr;
    QCheckBox* m_nearest = nullptr;
    QStackedWidget* m_stack = nullptr;
    QLabel* m_message = nullptr;
    internal::CurvesChart* m_chart = nullptr;
    bool m_stale = true;  // joint or clip changed while hidden
};

}  // namespace ui
