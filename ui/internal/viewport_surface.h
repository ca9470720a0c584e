#pragma once
// The viewport's GL window: a QOpenGLWindow that ViewportWidget places in itself with
// QWidget::createWindowContainer(). In a window of its own the frame goes to the screen by
// a blit and a swap; a QOpenGLWidget's frame is composited with the whole top-level window
// through OpenGL every frame, which on a software rasteriser cost more than drawing the
// body (Xvfb + llvmpipe, 2 cores, 1280x800: 45 fps as a QOpenGLWidget; docs/render.md).
//
// It draws nothing of its own: its GL callbacks (initializeGL, resizeGL, paintGL) and the
// input it receives (mouse, wheel, keys) go to its ViewportWidget, which also receives the
// events tests send to it directly; drags over it go to the top-level window, which opens
// dropped files. Rendering goes to an extra framebuffer blitted on swap
// (PartialUpdateBlit), so grabFramebuffer() reads the last frame, never a stale back buffer.

#include <QOpenGLWindow>

namespace ui {
class ViewportWidget;
}

namespace ui::internal {

class ViewportSurface : public QOpenGLWindow {
    Q_OBJECT
public:
    explicit ViewportSurface(ViewportWidget* owner);

    // Schedules a frame at the next turn of the event loop. QWindow::requestUpdate() alone
    // waits Qt's idle delay first (5 ms on xcb), a third of a 60 Hz frame.
    void requestFrame();
    // Draws a frame now (outside paintGL only), for a grab that must show the current state.
    void paintNow();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    bool event(QEvent* event) override;

private:
    ViewportWidget* m_owner;
    bool m_dragAccepted = false;  // the window took the drag now over this window
};

}  // namespace ui::internal
