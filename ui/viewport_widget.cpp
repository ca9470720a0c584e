#include "ui/viewport_widget.h"

#include <QDir>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLoggingCategory>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QScreen>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/clip_bounds.h"
#include "render/context_format.h"
#include "render/framing.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "ui/comparison.h"
#include "ui/internal/format.h"
#include "ui/internal/picking.h"
#include "ui/internal/viewport_surface.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr float kDefaultYaw = 30.0f;
constexpr float kDefaultPitch = 12.0f;
constexpr int kVertexMarkerPx = 7;

render::DisplayMode toRender(Session::DisplayMode mode) {
    switch (mode) {
        case Session::DisplayMode::Shaded:
            return render::DisplayMode::Shaded;
        case Session::DisplayMode::Wireframe:
            return render::DisplayMode::Wireframe;
        case Session::DisplayMode::WeightHeatmap:
            return render::DisplayMode::Weights;
        case Session::DisplayMode::DominantJoint:
            return render::DisplayMode::Dominant;
        case Session::DisplayMode::InfluenceCount:
            return render::DisplayMode::Influences;
        case Session::DisplayMode::WeightError:
            return render::DisplayMode::WeightError;
        case Session::DisplayMode::Difference:
        case Session::DisplayMode::VolumeChange:
            return render::DisplayMode::Scalar;
    }
    return render::DisplayMode::Shaded;
}

// Text on a translucent dark plate, readable over any mesh colour.
void drawLabel(QPainter& painter, const QPointF& topLeft, const QString& text,
               const QColor& color) {
    const QFontMetrics fm = painter.fontMetrics();
    const QRectF box(topLeft, QSizeF(fm.horizontalAdvance(text) + 8, fm.height() + 2));
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 150));
    painter.drawRoundedRect(box, 3, 3);
    painter.setPen(color);
    painter.drawText(box, Qt::AlignCenter, text);
    painter.setBrush(Qt::NoBrush);
}

}  // namespace

QSurfaceFormat ViewportWidget::surfaceFormat() {
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(0);  // antialiasing is the renderer's (ViewportState::antialiasing())
    format.setSwapInterval(0);
    return render::preferredFormat(format);  // 4.3 core where available, else 3.3 core
}

ViewportWidget::ViewportWidget(Session* session, QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("viewport"));
    const QSurfaceFormat format = surfaceFormat();
    // A default format set before the application existed asked for 4.3 untested; on a
    // 3.3-only machine lower it too, so the window's own contexts match the viewport's.
    if (QSurfaceFormat::defaultFormat().version() > format.version()) {
        QSurfaceFormat lowered = QSurfaceFormat::defaultFormat();
        lowered.setVersion(format.majorVersion(), format.minorVersion());
        QSurfaceFormat::setDefaultFormat(lowered);
    }
    m_surface = new internal::ViewportSurface(this);
    m_surface->setFormat(format);
    QWidget* container = QWidget::createWindowContainer(m_surface, this);
    container->setObjectName(QStringLiteral("viewportContainer"));
    container->setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container);
    setFocusPolicy(Qt::StrongFocus);
    setFocusProxy(container);  // keys typed into the GL window come back here (surface)
    setMouseTracking(true);    // hover feedback over joints and bones
    setMinimumSize(320, 240);
    m_camera.yawDeg = kDefaultYaw;
    m_camera.pitchDeg = kDefaultPitch;
    m_frameTimer.setSingleShot(true);
    m_frameTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_frameTimer, &QTimer::timeout, this, &ViewportWidget::requestFrame);
    // The next frame is planned once this one is on screen: composition and the swap come
    // after paintGL() and, on a software rasteriser, take longer than paintGL itself.
    // Planned from the end of paintGL, the timer fired while the swap still blocked, and
    // each frame waited for it on top (35 fps where back-to-back frames gave 45).
    connect(m_surface, &QOpenGLWindow::frameSwapped, this, &ViewportWidget::scheduleNextFrame);
    setSession(session);
    watchShaders();
}

void ViewportWidget::watchShaders() {
#ifndef NDEBUG
    // Shader hot reload (conventions item 9): render/ reads $SKINSPECT_SHADER_DIR in debug
    // builds; rebuild when a file there changes, keeping the old programs on failure.
    const QString dir = qEnvironmentVariable("SKINSPECT_SHADER_DIR");
    if (dir.isEmpty()) return;
    m_shaderWatcher = new QFileSystemWatcher(this);
    for (const QFileInfo& file :
         QDir(dir).entryInfoList({"*.vert", "*.frag", "*.geom"}, QDir::Files))
        m_shaderWatcher->addPath(file.absoluteFilePath());
    connect(m_shaderWatcher, &QFileSystemWatcher::fileChanged, this, [this](const QString& path) {
        // Editors replace files on save: watch the new one.
        if (!m_shaderWatcher->files().contains(path) && QFileInfo::exists(path))
            m_shaderWatcher->addPath(path);
        reloadShaders();
    });
#endif
}

void ViewportWidget::reloadShaders() {
    if (!m_renderer) return;
    m_surface->makeCurrent();
    QString error;
    if (m_renderer->reloadShaders(&error))
        m_error.clear();
    else
        m_error = tr("Shader reload failed (the previous shaders stay in use): %1").arg(error);
    m_surface->doneCurrent();
    requestFrame();
}

ViewportWidget::~ViewportWidget() {
    if (m_session) m_session->setFrameDriven(false);
    cleanup();
}

void ViewportWidget::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (m_session) m_session->setFrameDriven(true);
}

void ViewportWidget::hideEvent(QHideEvent* event) {
    QWidget::hideEvent(event);
    if (m_session) m_session->setFrameDriven(false);
}

void ViewportWidget::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) m_session->setFrameDriven(false);
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    if (m_session) disconnect(m_session->comparison(), nullptr, this, nullptr);
    if (m_session) disconnect(m_session->overlays(), nullptr, this, nullptr);
    if (m_session) disconnect(m_session->viewportState(), nullptr, this, nullptr);
    m_session = session;
    if (m_session && isVisible()) m_session->setFrameDriven(true);
    if (m_session) {
        // While playing, the frame timer paces the redraws; the pose paintGL's own tick()
        // changes is the frame being drawn, not a reason for another one straight after
        // (that bypassed the pacing: frames back to back, as fast as the CPU allowed).
        auto redraw = [this] {
            if (!m_frameTimer.isActive() && !m_painting) requestFrame();
        };
        connect(m_session, &Session::characterChanged, this, &ViewportWidget::onCharacterChanged);
        connect(m_session, &Session::backendNameChanged, this, [this, redraw] {
            m_backendDirty = true;
            redraw();
        });
        connect(m_session, &Session::poseChanged, this, redraw);
        connect(m_session, &Session::playingChanged, this, redraw);
        connect(m_session, &Session::selectedJointChanged, this, redraw);
        connect(m_session, &Session::selectedVertexChanged, this, redraw);
        connect(m_session, &Session::heatmapJointChanged, this, redraw);
        connect(m_session, &Session::displayModeChanged, this, redraw);
        connect(m_session, &Session::skeletonVisibleChanged, this, redraw);
        connect(m_session->viewportState(), &ViewportState::vsyncChanged, this, redraw);
        connect(m_session->viewportState(), &ViewportState::antialiasingChanged, this, redraw);
        // The Compare heatmaps and the ghost (their values are read in paintGL).
        const Comparison* comparison = m_session->comparison();
        connect(comparison, &Comparison::resultsChanged, this, redraw);
        connect(comparison, &Comparison::ghostVisibleChanged, this, redraw);
        connect(comparison, &Comparison::autoRangeChanged, this, redraw);
        connect(comparison, &Comparison::rangeMaxChanged, this, redraw);
        const ViewOverlays* overlays = m_session->overlays();
        connect(overlays, &ViewOverlays::gridVisibleChanged, this, redraw);
        connect(overlays, &ViewOverlays::axisGizmoVisibleChanged, this, redraw);
        connect(overlays, &ViewOverlays::jointAxesVisibleChanged, this, redraw);
        connect(overlays, &ViewOverlays::jointNamesVisibleChanged, this, redraw);
    }
    onCharacterChanged();
}

void ViewportWidget::onCharacterChanged() {
    m_characterDirty = true;
    m_backendDirty = true;
    m_jointLabelsDirty = true;
    // Reload keeps the view; another character is framed.
    const QString path = m_session ? m_session->document()->characterPath() : QString();
    if (path != m_framedPath) m_needsFraming = true;
    m_framedPath = path;
    requestFrame();
}

void ViewportWidget::requestFrame() {
    m_surface->requestFrame();
}

QImage ViewportWidget::grabFramebuffer() {
    if (!m_surface->isExposed()) return {};
    m_surface->paintNow();
    return m_surface->grabFramebuffer();
}

QWindow* ViewportWidget::surface() const {
    return m_surface;
}

void ViewportWidget::setCamera(const render::OrbitCamera& camera) {
    m_camera = camera;
    m_needsFraming = false;
    requestFrame();
}

void ViewportWidget::frameAll() {
    if (!m_session || !m_session->document()->character()) return;
    const float aspect =
        static_cast<float>(deviceWidth()) / static_cast<float>(std::max(deviceHeight(), 1));
    // The whole current clip is framed, so that it stays in view while it plays.
    const core::Animation* clip = m_session->currentAnimation();
    // Fitted to the mesh's points (render::PointFraming), not to their box: from an oblique
    // view a box's corners left the figure well inside the frame.
    render::PointFraming framing(m_camera, aspect);
    const bool clipFramed =
        clip && clip->jointCount() == m_session->document()->character()->skeleton.jointCount() &&
        core::visitClipKeys(*m_session->document()->character(), *clip,
                            [&framing](std::span<const glm::vec3> p) { framing.add(p); }) > 0 &&
        framing.applyTo(m_camera);
    if (!clipFramed) {
        const render::OrbitCamera framed =
            render::frameCharacter(*m_session->document()->character(), m_session->pose(),
                                   m_camera.yawDeg, m_camera.pitchDeg, aspect);
        m_camera.target = framed.target;
        m_camera.distance = framed.distance;
    }
    m_needsFraming = false;
    requestFrame();
}

void ViewportWidget::frameSelected() {
    if (!m_session || !m_session->document()->character()) return;
    const core::Character& character = *m_session->document()->character();
    const core::Pose& pose = m_session->pose();
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    const auto grow = [&](const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    const int joint = m_session->selectedJoint();
    // The joint and every joint under it, through the skeleton's child lists.
    std::vector<int> pending;
    if (joint >= 0 && joint < pose.jointCount()) pending.push_back(joint);
    while (!pending.empty()) {
        const int j = pending.back();
        pending.pop_back();
        grow(pose.positions[static_cast<size_t>(j)]);
        for (int child : character.skeleton.children(j)) pending.push_back(child);
    }
    if (m_session->selectedVertex() >= 0)
        grow(m_session->deformedVertex(m_session->selectedVertex()));
    if (!(lo.x <= hi.x)) return frameAll();
    const glm::vec3 half = glm::max((hi - lo) * 0.5f, glm::vec3(0.05f * character.mesh.size()));
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float aspect =
        static_cast<float>(deviceWidth()) / static_cast<float>(std::max(deviceHeight(), 1));
    m_camera.frameAll(centre - half, centre + half, aspect);
    requestFrame();
}

int ViewportWidget::samples() const {
    const int chosen =
        m_session ? m_session->viewportState()->antialiasing() : ViewportState::kAutoAntialiasing;
    return chosen == ViewportState::kAutoAntialiasing
               ? render::defaultSamplesFor(m_glRenderer.toStdString())
               : chosen;
}

std::string ViewportWidget::drawnBackend() const {
    return m_renderer ? m_renderer->backendName() : std::string();
}

int ViewportWidget::deviceWidth() const {
    return std::max(1, static_cast<int>(std::lround(width() * devicePixelRatioF())));
}
int ViewportWidget::deviceHeight() const {
    return std::max(1, static_cast<int>(std::lround(height() * devicePixelRatioF())));
}

glm::vec2 ViewportWidget::toDevice(const QPointF& position) const {
    const auto dpr = static_cast<float>(devicePixelRatioF());
    return {static_cast<float>(position.x()) * dpr, static_cast<float>(position.y()) * dpr};
}

// --- GL lifecycle ------------------------------------------------------------------------

void ViewportWidget::initializeGL() {
    initializeOpenGLFunctions();
    connect(m_surface->context(), &QOpenGLContext::aboutToBeDestroyed, this,
            &ViewportWidget::cleanup, Qt::DirectConnection);
    m_renderer = std::make_unique<render::Renderer>();
    m_error.clear();
    if (!m_renderer->initialize(&m_error)) m_renderer.reset();
    m_characterDirty = true;
    m_backendDirty = true;
    m_glRenderer = QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    if (m_session) {
        const QSurfaceFormat f = m_surface->context()->format();
        m_session->viewportState()->setRendererInfo(
            tr("%1 (OpenGL %2.%3)").arg(m_glRenderer).arg(f.majorVersion()).arg(f.minorVersion()));
    }
}

void ViewportWidget::cleanup() {
    if (!m_renderer) return;
    m_surface->makeCurrent();
    m_renderer.reset();  // releases every GL resource while the context is current
    m_surface->doneCurrent();
    m_characterDirty = true;
    m_backendDirty = true;
}

void ViewportWidget::resizeGL(int, int) {
    if (m_renderer) m_renderer->resize(deviceWidth(), deviceHeight());
}

bool ViewportWidget::syncRenderer() {
    const auto character = m_session ? m_session->document()->character() : nullptr;
    if (m_characterDirty) {
        m_characterDirty = false;
        m_backendDirty = true;
        m_renderer->clearCharacter();
        if (character && !m_renderer->setCharacter(*character, &m_error)) return false;
        m_renderer->setTexture(m_session ? m_session->document()->texture()
                                         : QImage());  // null: checker
        m_error.clear();
    }
    if (m_backendDirty && character) {
        m_backendDirty = false;
        const std::string name = m_session->backendName().toStdString();
        QString reason;
        if (!m_renderer->setBackend(m_session->backends().create(name), *character, &reason)) {
            // The renderer keeps what it ran; the Session moves the selection back to it and
            // the Backend dock says why (not a line at the foot of the viewport).
            const QString running = QString::fromStdString(m_renderer->backendName());
            m_session->refuseBackend(QString::fromStdString(name), reason, running);
            return !running.isEmpty();
        }
    }
    return true;
}

render::DrawOptions ViewportWidget::drawOptions() const {
    render::DrawOptions options;
    options.mode = toRender(m_session->displayMode());
    options.weightJoint = m_session->heatmapJoint();
    options.skeleton = m_session->isSkeletonVisible();
    options.selectedJoint = m_session->selectedJoint();
    const ViewOverlays& overlays = *m_session->overlays();
    options.grid = overlays.isGridVisible();
    options.axisGizmo = overlays.isAxisGizmoVisible();
    options.jointAxes = overlays.areJointAxesVisible();
    setCompareOptions(options);
    return options;
}

void ViewportWidget::setCompareOptions(render::DrawOptions& options) const {
    Comparison& comparison = *m_session->comparison();
    switch (m_session->displayMode()) {
        case Session::DisplayMode::Difference:
            options.scalars = comparison.distances();  // metres, like the range below
            options.scalarMin = 0.0f;
            options.scalarMax = static_cast<float>(comparison.displayMaxMetres());
            options.scalarRamp = render::ScalarRamp::Sequential;
            options.scalarVersion = comparison.resultVersion();
            break;
        case Session::DisplayMode::VolumeChange:
            options.scalars = comparison.volumeLogRatio();
            options.scalarMin = -Comparison::kVolumeRangeLog2;
            options.scalarMax = Comparison::kVolumeRangeLog2;
            options.scalarRamp = render::ScalarRamp::Diverging;
            options.scalarVersion = comparison.volumeVersion();
            break;
        default:
            break;
    }
    if (comparison.isGhostVisible()) {
        options.ghostPositions = comparison.positionsB();
        options.ghostVersion = comparison.resultVersion();
        // Over a heatmap the edges must leave its colours readable.
        if (options.mode == render::DisplayMode::Scalar) options.ghostColor.a = 0.3f;
    }
}

void ViewportWidget::paintGL() {
    QElapsedTimer frame;
    frame.start();
    // The renderer's GL calls go between begin/endNativePainting(), so that QPainter
    // restores its own state afterwards for the overlay (Qt's QOpenGLWindow contract).
    QPainter painter(m_surface);
    painter.beginNativePainting();
    if (!m_renderer) {
        glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        painter.endNativePainting();
        return paintMessage(painter, tr("OpenGL 3.3 core is not available: %1").arg(m_error));
    }
    m_renderer->resize(deviceWidth(), deviceHeight());
    if (m_session) {
        m_painting = true;  // the tick's poseChanged is this frame (see setSession)
        m_session->tick();
        m_painting = false;
    }
    const bool ready = syncRenderer();
    const bool hasCharacter = ready && m_session && m_session->document()->character();
    if (hasCharacter && m_needsFraming) frameAll();
    m_drawn = m_session ? drawOptions() : render::DrawOptions{};
    m_renderer->setSamples(samples());
    const core::Pose empty;
    const bool drawn =
        m_renderer->draw(hasCharacter ? m_session->pose() : empty, m_drawn, m_camera);
    // QPainter re-syncs only the state it owns: the depth test the renderer left on would
    // hide the 2D overlay behind the mesh.
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    painter.endNativePainting();
    if (!hasCharacter) {
        return paintMessage(
            painter, m_error.isEmpty()
                         ? tr("Open a character (File ▸ Open Character…) or drop a .basemesh here.")
                         : m_error);
    }
    if (!drawn) m_error = m_renderer->errorString();
    ++m_framesDrawn;
    paintOverlay(painter);
    recordFrame(static_cast<double>(frame.nsecsElapsed()) * 1e-6);
}

void ViewportWidget::paintMessage(QPainter& painter, const QString& text) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void ViewportWidget::paintOverlay(QPainter& painter) {
    painter.setRenderHint(QPainter::Antialiasing);
    const core::Character& character = *m_session->document()->character();
    const int joint = m_session->selectedJoint();
    const bool names = m_session->overlays()->areJointNamesVisible();
    if (names) paintJointNames(painter);  // the selected one among them, bold
    if (joint >= 0 && m_drawn.skeleton && !names) {
        const QPointF p = jointPosition(joint);
        drawLabel(painter, p + QPointF(10, -22),
                  QStringLiteral("%1 #%2").arg(jointName(character.skeleton, joint)).arg(joint),
                  QColor(255, 214, 170));
    }
    const int vertex = m_session->selectedVertex();
    if (vertex >= 0) {
        const QPointF p = vertexPosition(vertex);
        painter.setPen(QPen(QColor(20, 20, 20), 3));
        painter.drawEllipse(p, kVertexMarkerPx, kVertexMarkerPx);
        painter.setPen(QPen(QColor(255, 80, 200), 2));
        painter.drawEllipse(p, kVertexMarkerPx, kVertexMarkerPx);
        drawLabel(painter, p + QPointF(kVertexMarkerPx + 3, kVertexMarkerPx - 2),
                  tr("vertex %1").arg(vertex), QColor(255, 150, 225));
    }
    if (!m_error.isEmpty()) {
        painter.setPen(QColor(255, 120, 100));
        painter.drawText(rect().adjusted(8, 8, -8, -8),
                         Qt::AlignLeft | Qt::AlignBottom | Qt::TextWordWrap, m_error);
    }
}

void ViewportWidget::paintJointNames(QPainter& painter) {
    const core::Skeleton& skeleton = m_session->document()->character()->skeleton;
    if (m_jointLabelsDirty) {
        std::vector<QString> names;
        for (int j = 0; j < skeleton.jointCount(); ++j) names.push_back(jointName(skeleton, j));
        m_jointLabels.setNames(std::move(names));
        m_jointLabelsDirty = false;
    }
    const core::Pose& pose = m_session->pose();
    const double dpr = devicePixelRatioF();
    std::vector<glm::vec3> positions(static_cast<size_t>(pose.jointCount()));
    for (size_t j = 0; j < positions.size(); ++j) {
        const glm::vec3 p = m_camera.project(pose.positions[j], deviceWidth(), deviceHeight());
        positions[j] = {p.x / dpr, p.y / dpr, p.z};
    }
    m_jointLabels.paint(painter, positions, m_session->selectedJoint(), dpr);
}

}  // namespace ui
