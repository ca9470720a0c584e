#pragma once
// The Joint Inspector's pose section (pose mode): the selected joint's hand rotation as
// three angles about its own X, Y and Z axes (core/pose_edit.h: degrees, X then Y then Z),
// each a slider with a typable spin box; Reset Joint, Reset All, a count of the edited
// joints, and "Pose the bind pose" (the edits on the bind pose instead of the clip). It
// reads and writes the Session only; the mesh follows through the active backend.

#include <QPointer>
#include <QWidget>
#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;
class QSlider;

namespace ui {
class Session;
}

namespace ui::internal {

class PoseEditor : public QWidget {
    Q_OBJECT
public:
    explicit PoseEditor(QWidget* parent = nullptr);
    void setSession(Session* session);

    // For tests: axis 0 (X), 1 (Y) or 2 (Z).
    QDoubleSpinBox* angleBox(int axis) const { return m_boxes[static_cast<size_t>(axis)]; }
    QSlider* angleSlider(int axis) const { return m_sliders[static_cast<size_t>(axis)]; }
    QPushButton* resetJointButton() const { return m_resetJoint; }
    QPushButton* resetAllButton() const { return m_resetAll; }
    QCheckBox* onBindBox() const { return m_onBind; }
    QString summaryText() const;

private:
    void addAxisRow(QGridLayout* grid, int axis);
    void refresh();
    void writeAngle(int axis, double degrees);

    QPointer<Session> m_session;
    std::array<QSlider*, 3> m_sliders{};
    std::array<QDoubleSpinBox*, 3> m_boxes{};
    QPushButton* m_resetJoint;
    QPushButton* m_resetAll;
    QCheckBox* m_onBind;
    QLabel* m_summary;
    bool m_refreshing = false;  // true while refresh() sets the controls
};

}  // namespace ui::internal
