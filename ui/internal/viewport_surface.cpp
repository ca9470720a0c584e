#include "ui/internal/viewport_surface.h"

#include <QCoreApplication>
#include <QDropEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace ui::internal {

ViewportSurface::ViewportSurface(ViewportWidget* owner)
    : QOpenGLWindow(QOpenGLWindow::PartialUpdateBlit), m_owner(owner) {}

void ViewportSurface::requestFrame() {
    update();  // marks the window dirty; Qt's own update request follows after its delay
    // Painted at once: an update request finding nothing dirty (this one's, or Qt's later)
    // does nothing, so two never paint twice.
    QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest));
}

void ViewportSurface::paintNow() {
    update();
    QEvent request(QEvent::UpdateRequest);
    QCoreApplication::sendEvent(this, &request);
}

void ViewportSurface::initializeGL() {
    m_owner->initializeGL();
}

void ViewportSurface::resizeGL(int width, int height) {
    m_owner->resizeGL(width, height);
}

void ViewportSurface::paintGL() {
    m_owner->paintGL();
}

bool ViewportSurface::event(QEvent* event) {
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonDblClick:
            m_owner->mousePressEvent(static_cast<QMouseEvent*>(event));
            return true;
        case QEvent::MouseMove:
            m_owner->mouseMoveEvent(static_cast<QMouseEvent*>(event));
            return true;
        case QEvent::MouseButtonRelease:
            m_owner->mouseReleaseEvent(static_cast<QMouseEvent*>(event));
            return true;
        case QEvent::Wheel:
            m_owner->wheelEvent(static_cast<QWheelEvent*>(event));
            return true;
        case QEvent::KeyPress:
            m_owner->keyPressEvent(static_cast<QKeyEvent*>(event));
            return event->isAccepted() || QOpenGLWindow::event(event);
        case QEvent::Leave:
            m_owner->leaveEvent(event);
            return true;
        // The window takes dropped files (MainWindow); over this native child window Qt
        // delivers the drag here, not to the widget beneath.
        case QEvent::DragEnter:
            QCoreApplication::sendEvent(m_owner->window(), event);
            m_dragAccepted = event->isAccepted();
            return true;
        case QEvent::DragMove:
            // As QWidgetWindow does for widgets: a drag the window took on entering stays
            // taken while it moves (the window has no dragMoveEvent of its own to say so).
            if (m_dragAccepted)
                static_cast<QDragMoveEvent*>(event)->acceptProposedAction();
            else
                event->ignore();
            return true;
        case QEvent::DragLeave:
        case QEvent::Drop:
            m_dragAccepted = false;
            return QCoreApplication::sendEvent(m_owner->window(), event);
        default:
            return QOpenGLWindow::event(event);
    }
}

}  // namespace ui::internal
