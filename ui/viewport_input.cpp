// ViewportWidget: frame pacing and statistics, picking, mouse and keyboard (the GL
// lifecycle, drawing and framing are in viewport_widget.cpp).
#include <QKeyEvent>
#include <QLoggingCategory>
#include <QMouseEvent>
#include <QScreen>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "render/renderer.h"
#include "ui/internal/format.h"
#include "ui/internal/picking.h"
#include "ui/internal/viewport_surface.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace ui {

namespace {

// QT_LOGGING_RULES="skinspect.frames.debug=true" prints the frame statistics the backend
// dock shows, every half second while playing (for measuring without reading the screen).
Q_LOGGING_CATEGORY(lcFrames, "skinspect.frames", QtWarningMsg)

constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 1.12f;  // one 15° notch
constexpr int kClickSlopPx = 4;             // a press that moves less is a click
constexpr float kPickRadiusPx = 10.0f;
constexpr qint64 kStatsWindowMs = 500;

}  // namespace

// --- Frame pacing and statistics -----------------------------------------------------------

void ViewportWidget::recordFrame(double frameMs) {
    const render::FrameStats& s = m_renderer->lastFrameStats();
    const bool gpuTimed = s.gpuMs >= 0.0;
    if (!m_statsClock.isValid() || m_statsFrames == 0) m_statsClock.start();
    ++m_statsFrames;
    m_sumSkin += s.skinMs;
    m_sumUpload += s.uploadMs;
    m_sumDraw += s.drawMs;
    m_sumGpu += gpuTimed ? s.gpuMs : 0.0;
    m_sumFrame += frameMs;
    m_sumGpuTimed = gpuTimed;
    const bool continuous = m_session->isPlaying();
    const qint64 elapsed = m_statsClock.elapsed();
    if (continuous && elapsed < kStatsWindowMs) return;
    render::FrameStats stats;
    const double n = m_statsFrames;
    stats.frames = m_statsFrames;
    // The clock started at the window's first frame: n frames span n - 1 periods (n / elapsed
    // read 3-5 % high over a half-second window).
    stats.fps =
        continuous && elapsed > 0 && n > 1 ? 1000.0 * (n - 1) / static_cast<double>(elapsed) : 0.0;
    stats.skinMs = m_sumSkin / n;
    stats.uploadMs = m_sumUpload / n;
    stats.drawMs = m_sumDraw / n;
    stats.gpuMs = m_sumGpuTimed ? m_sumGpu / n : -1.0;
    stats.frameMs = m_sumFrame / n;
    m_session->viewportState()->setFrameStats(stats);
    qCDebug(
        lcFrames,
        "%.1f fps, frame %.2f ms (skinning %.3f, upload %.3f, draw %.2f%s), %dx%d px, %s, MSAA %d",
        stats.fps, stats.frameMs, stats.skinMs, stats.uploadMs,
        stats.gpuTimed() ? stats.gpuMs : stats.drawMs, stats.gpuTimed() ? " gpu" : "",
        deviceWidth(), deviceHeight(), m_renderer->backendName().c_str(), m_renderer->samples());
    m_statsFrames = 0;
    m_sumSkin = m_sumUpload = m_sumDraw = m_sumGpu = m_sumFrame = 0.0;
}

void ViewportWidget::scheduleNextFrame() {
    if (!m_session || !m_session->isPlaying()) return;
    int intervalMs = 0;  // vsync off: draw again as soon as the event loop allows
    if (m_session->viewportState()->vsync()) {
        const double hz = screen() ? screen()->refreshRate() : 60.0;
        const double period = 1000.0 / std::max(hz, 1.0);
        if (!m_paceClock.isValid()) m_paceClock.start();
        const double now = static_cast<double>(m_paceClock.nsecsElapsed()) * 1e-6;
        // Frames on a cadence of deadlines one refresh period apart, not one period after
        // each frame's start: the timer's whole milliseconds and the event loop's latency
        // then no longer add up (16 ms from each start gave 59.5 fps at 60 Hz). A frame a
        // period late or more restarts the cadence from now rather than rushing to catch up.
        m_nextFrameMs += period;
        if (m_nextFrameMs < now - period) m_nextFrameMs = now;
        intervalMs = static_cast<int>(std::max(0.0, std::floor(m_nextFrameMs - now)));
    }
    if (intervalMs == 0)
        requestFrame();  // late already: straight on, without a timer's round trip
    else
        m_frameTimer.start(intervalMs);
}

// --- Picking ---------------------------------------------------------------------------

QPointF ViewportWidget::jointPosition(int joint) const {
    if (!m_session || joint < 0 || joint >= m_session->pose().jointCount()) return {-1, -1};
    const glm::vec3 p = m_camera.project(m_session->pose().positions[static_cast<size_t>(joint)],
                                         deviceWidth(), deviceHeight());
    const double dpr = devicePixelRatioF();
    return {p.x / dpr, p.y / dpr};
}

QPointF ViewportWidget::vertexPosition(int vertex) const {
    if (!m_session || !m_session->document()->character()) return {-1, -1};
    if (vertex < 0 || vertex >= m_session->document()->character()->mesh.vertexCount())
        return {-1, -1};
    // The one vertex (the marker follows it every frame): not the whole mesh on the CPU.
    const glm::vec3 p =
        m_camera.project(m_session->deformedVertex(vertex), deviceWidth(), deviceHeight());
    const double dpr = devicePixelRatioF();
    return {p.x / dpr, p.y / dpr};
}

int ViewportWidget::jointAt(const QPoint& position) const {
    if (!m_session || !m_session->document()->character() || !m_session->isSkeletonVisible())
        return -1;
    const float radius = kPickRadiusPx * static_cast<float>(devicePixelRatioF());
    return picking::pickJointOrBone(m_session->document()->character()->skeleton, m_session->pose(),
                                    m_camera, toDevice(position), deviceWidth(), deviceHeight(),
                                    radius);
}

int ViewportWidget::vertexAt(const QPoint& position) const {
    if (!m_session || !m_session->document()->character()) return -1;
    const picking::Ray ray =
        picking::rayThroughPixel(m_camera, toDevice(position), deviceWidth(), deviceHeight());
    return picking::pickVertex(m_session->deformedPositions(),
                               m_session->document()->character()->mesh.triangles(), ray);
}

void ViewportWidget::pick(const QPoint& position) {
    if (!m_session) return;
    const int joint = jointAt(position);
    if (joint >= 0) return m_session->setSelectedJoint(joint);
    m_session->setSelectedVertex(vertexAt(position));
}

// --- Mouse and keyboard ----------------------------------------------------------------------

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    m_pressPosition = m_lastPosition = event->position().toPoint();
    m_dragButton = event->button();
    m_dragged = false;
    // Ctrl + left drag turns the selected joint (pose mode) instead of the camera.
    m_posing = m_dragButton == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier) &&
               m_session && m_session->selectedJoint() >= 0;
    event->accept();
}

void ViewportWidget::turnSelectedJoint(const QPoint& from, const QPoint& to) {
    // The angle swept about the joint's image, counter-clockwise on screen, becomes a turn
    // about the view axis towards the eye (what Blender's R does).
    const int joint = m_session->selectedJoint();
    const QPointF centre = jointPosition(joint);
    const QPointF a = QPointF(from) - centre, b = QPointF(to) - centre;
    if (std::hypot(a.x(), a.y()) < 3.0 || std::hypot(b.x(), b.y()) < 3.0) return;
    const double swept = std::atan2(-b.y(), b.x()) - std::atan2(-a.y(), a.x());
    const double angle = std::remainder(swept, 2.0 * M_PI);
    const glm::quat turn = glm::angleAxis(static_cast<float>(angle), -m_camera.forward());
    m_session->turnJoint(joint, turn);
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPoint position = event->position().toPoint();
    if (m_dragButton == Qt::NoButton) return updateHover(position);
    if ((position - m_pressPosition).manhattanLength() > kClickSlopPx) m_dragged = true;
    if (!m_dragged) return;
    const QPoint delta = position - m_lastPosition;
    if (m_posing) {
        turnSelectedJoint(m_lastPosition, position);
        m_lastPosition = position;
        return;
    }
    m_lastPosition = position;
    const bool pan = m_dragButton != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier);
    if (pan) {
        const auto dpr = static_cast<float>(devicePixelRatioF());
        m_camera.pan(static_cast<float>(delta.x()) * dpr, static_cast<float>(delta.y()) * dpr,
                     static_cast<float>(deviceHeight()));
    } else {
        m_camera.orbit(-static_cast<float>(delta.x()) * kOrbitDegreesPerPixel,
                       static_cast<float>(delta.y()) * kOrbitDegreesPerPixel);
    }
    m_needsFraming = false;
    requestFrame();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != m_dragButton) return;
    if (!m_dragged && m_dragButton == Qt::LeftButton && !m_posing)
        pick(event->position().toPoint());
    m_dragButton = Qt::NoButton;
    m_posing = false;
}

void ViewportWidget::updateHover(const QPoint& position) {
    // A pointing hand and the joint's name over what a click would select.
    const int joint = jointAt(position);
    if (joint == m_hoveredJoint) return;
    m_hoveredJoint = joint;
    // On the GL window, which is under the pointer (the widget beneath never sees it).
    m_surface->setCursor(joint >= 0 ? Qt::PointingHandCursor : Qt::ArrowCursor);
    // The window system's events reach the GL window, which has no tooltips of its own.
    if (joint >= 0 && m_session && m_session->document()->character())
        QToolTip::showText(mapToGlobal(position),
                           QStringLiteral("%1 #%2")
                               .arg(jointName(m_session->document()->character()->skeleton, joint))
                               .arg(joint),
                           this);
    else
        QToolTip::hideText();
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    const float steps = static_cast<float>(event->angleDelta().y()) / 120.0f;
    if (steps == 0.0f) return;
    m_camera.zoom(std::pow(kZoomPerWheelStep, steps));
    m_needsFraming = false;
    requestFrame();
    event->accept();
}

void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && m_session) {
        m_session->setSelectedVertex(-1);
        m_session->setSelectedJoint(-1);
        return;
    }
    QWidget::keyPressEvent(event);
}

void ViewportWidget::leaveEvent(QEvent* event) {
    if (m_hoveredJoint >= 0) QToolTip::hideText();
    m_hoveredJoint = -1;
    QWidget::leaveEvent(event);
}

}  // namespace ui
