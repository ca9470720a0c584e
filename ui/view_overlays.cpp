// ui::ViewOverlays: setters that emit only on a real change.
#include "ui/view_overlays.h"

namespace ui {

void ViewOverlays::setGridVisible(bool visible) {
    if (visible == m_grid) return;
    m_grid = visible;
    emit gridVisibleChanged(visible);
}

void ViewOverlays::setAxisGizmoVisible(bool visible) {
    if (visible == m_axisGizmo) return;
    m_axisGizmo = visible;
    emit axisGizmoVisibleChanged(visible);
}

void ViewOverlays::setJointAxesVisible(bool visible) {
    if (visible == m_jointAxes) return;
    m_jointAxes = visible;
    emit jointAxesVisibleChanged(visible);
}

void ViewOverlays::setJointNamesVisible(bool visible) {
    if (visible == m_jointNames) return;
    m_jointNames = visible;
    emit jointNamesVisibleChanged(visible);
}

}  // namespace ui
