#pragma once
// The 3D viewport, the main window's central widget (conventions item 13). It draws into a
// GL window of its own (internal::ViewportSurface, a QOpenGLWindow in a window container:
// no composition of the GL frame with the other widgets, see viewport_surface.h), whose GL
// callbacks and input come here. It owns a render::Renderer, created in initializeGL() and
// released in cleanup() (connected to the context's aboutToBeDestroyed and called from the
// destructor, between makeCurrent() and doneCurrent()), and draws the Session's pose with the
// Session's display options and orientation aids (Session::overlays(): grid, axis gizmo and joint
// axes in GL, joint names with QPainter over the GL image, only while they are on).
//
// Mouse: left drag orbits, right/middle (or Shift+left) drag pans, the wheel zooms; a click
// selects the joint or bone under the cursor (when the skeleton is shown), else the vertex
// of the mesh under it. Esc clears the selection. While playing it redraws continuously,
// paced to the display refresh when the Session's viewportState()->vsync() is on, flat out when
// off, and reports frame times to the Session.

#include <QElapsedTimer>
#include <QFileSystemWatcher>
#include <QImage>
#include <QOpenGLFunctions>
#include <QPointer>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWidget>
#include <memory>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/camera.h"
#include "render/joint_labels.h"
#include "render/render_options.h"

namespace render {
class Renderer;
}

class QPainter;

namespace ui {

class Session;
namespace internal {
class ViewportSurface;
}

class ViewportWidget : public QWidget, protected QOpenGLFunctions {
    Q_OBJECT
public:
    explicit ViewportWidget(Session* session, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    // The format the viewport asks for (OpenGL 4.3 core where the machine has it, else 3.3
    // core: render::preferredFormat(); depth, no multisampling: the renderer antialiases;
    // swap interval 0: the viewport paces itself). Set it as the default before creating
    // the QApplication (it then asks for 4.3; the constructor lowers the default to 3.3
    // where 4.3 cannot be made).
    static QSurfaceFormat surfaceFormat();

    void setSession(Session* session);
    Session* session() const { return m_session; }

    render::OrbitCamera camera() const { return m_camera; }
    void setCamera(const render::OrbitCamera& camera);
    // Frames the character as posed now, keeping the view direction.
    void frameAll();
    // Frames the selected joint with the joints under it (and the selected vertex), at the
    // current pose, seen in context: at least a tenth of the character's size. Without a
    // selection, frameAll().
    void frameSelected();

    // What the last frame drew (for tests and the status line).
    const render::DrawOptions& drawnOptions() const { return m_drawn; }
    std::string drawnBackend() const;
    // The MSAA samples frames are drawn with: the ViewportState's antialiasing, its automatic
    // value resolved for this GL_RENDERER (render::defaultSamplesFor()).
    int samples() const;
    // Frames drawn with a character since construction (tests: one clock tick per frame).
    int framesDrawn() const { return m_framesDrawn; }
    // Empty while the renderer works; else why the viewport shows no character.
    QString errorString() const { return m_error; }
    // Draws a frame of the current state and returns it (device pixels; null before the
    // window was first shown), as QOpenGLWidget::grabFramebuffer() did.
    QImage grabFramebuffer();
    // The GL window the frames are drawn in (tests: events as the window system sends them).
    QWindow* surface() const;

    // Picking in widget coordinates (logical pixels, y down). -1 when nothing is there.
    int jointAt(const QPoint& position) const;
    int vertexAt(const QPoint& position) const;
    // Where a joint / deformed vertex of the current pose appears, in widget coordinates.
    QPointF jointPosition(int joint) const;
    QPointF vertexPosition(int vertex) const;

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    // Shown, the viewport drives the Session's clock (a tick before each frame while
    // playing: Session::setFrameDriven); hidden, it hands the clock back.
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    friend class internal::ViewportSurface;  // its GL callbacks and input come here
    void initializeGL();
    void resizeGL(int width, int height);
    void paintGL();
    void requestFrame();
    void cleanup();
    void watchShaders();
    void reloadShaders();
    void onCharacterChanged();
    bool syncRenderer();
    render::DrawOptions drawOptions() const;
    // The Compare modes' scalars and the ghost: spans into the Comparison's buffers, valid
    // until its next recomputation (m_drawn keeps them only for tests to look at).
    void setCompareOptions(render::DrawOptions& options) const;
    void paintOverlay(QPainter& painter);
    void paintJointNames(QPainter& painter);
    void paintMessage(QPainter& painter, const QString& text);
    void recordFrame(double frameMs);
    void scheduleNextFrame();
    void pick(const QPoint& position);
    void updateHover(const QPoint& position);
    // Pose mode by mouse: turns the selected joint about the view axis by the angle the
    // pointer swept around the joint's image from `from` to `to`.
    void turnSelectedJoint(const QPoint& from, const QPoint& to);
    glm::vec2 toDevice(const QPointF& position) const;
    int deviceWidth() const;
    int deviceHeight() const;

    QPointer<Session> m_session;
    internal::ViewportSurface* m_surface = nullptr;  // owned by its window container
    std::unique_ptr<render::Renderer> m_renderer;
    render::OrbitCamera m_camera;
    render::DrawOptions m_drawn;
    bool m_characterDirty = true;
    bool m_backendDirty = true;
    bool m_needsFraming = true;
    QString m_framedPath;  // the character the camera was framed for
    QString m_glRenderer;  // GL_RENDERER of the context, once initialised
    QString m_error;

    QPoint m_pressPosition;
    QPoint m_lastPosition;
    Qt::MouseButton m_dragButton = Qt::NoButton;
    bool m_dragged = false;
    bool m_posing = false;  // a Ctrl + left drag turning the selected joint
    int m_hoveredJoint = -1;
    render::JointLabels m_jointLabels;  // names of the character they were made for
    bool m_jointLabelsDirty = true;

    QFileSystemWatcher* m_shaderWatcher = nullptr;  // debug builds with SKINSPECT_SHADER_DIR
    QTimer m_frameTimer;                            // paces continuous redraws
    QElapsedTimer m_paceClock;                      // the frame cadence's clock
    double m_nextFrameMs = 0.0;                     // the next frame's deadline on it
    bool m_painting = false;                        // inside paintGL()'s clock tick
    int m_framesDrawn = 0;
    QElapsedTimer m_statsClock;  // averaging window for the frame stats
    int m_statsFrames = 0;
    double m_sumSkin = 0.0, m_sumUpload = 0.0, m_sumDraw = 0.0, m_sumGpu = 0.0;
    double m_sumFrame = 0.0;
    bool m_sumGpuTimed = false;
};

}  // namespace ui
