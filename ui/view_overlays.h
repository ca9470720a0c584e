#pragma once
// ui::ViewOverlays: which orientation aids the viewport draws over the character (the ground
// grid, the corner axis gizmo, each joint's local axes, joint names). Part of the editor
// state, owned by the Session (Session::overlays()); the viewport and the View menu read and
// write it. Each setter emits its …Changed signal only when the value actually changes.

#include <QObject>

namespace ui {

class ViewOverlays : public QObject {
    Q_OBJECT
public:
    explicit ViewOverlays(QObject* parent = nullptr) : QObject(parent) {}

    bool isGridVisible() const { return m_grid; }
    bool isAxisGizmoVisible() const { return m_axisGizmo; }
    bool areJointAxesVisible() const { return m_jointAxes; }
    bool areJointNamesVisible() const { return m_jointNames; }

public slots:
    void setGridVisible(bool visible);
    void setAxisGizmoVisible(bool visible);
    void setJointAxesVisible(bool visible);
    void setJointNamesVisible(bool visible);

signals:
    void gridVisibleChanged(bool visible);
    void axisGizmoVisibleChanged(bool visible);
    void jointAxesVisibleChanged(bool visible);
    void jointNamesVisibleChanged(bool visible);

private:
    bool m_grid = true;
    bool m_axisGizmo = true;
    bool m_jointAxes = false;
    bool m_jointNames = false;
};

}  // namespace ui
