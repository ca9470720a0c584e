#include "ui/viewport_widget.h"

#include <QDir>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLoggingCategory>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QScreen>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/clip_bounds.h"
#include "render/context_format.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "ui/comparison.h"
#include "ui/internal/format.h"
#include "ui/internal/picking.h"
#include "ui/session.h"

namespace ui {

namespace {

// QT_LOGGING_RULES="skinspect.frames.debug=true" prints the frame statistics the backend
// dock shows, every half second while playing (for measuring without reading the screen).
Q_LOGGING_CATEGORY(lcFrames, "skinspect.frames", QtWarningMsg)

constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 1.12f;  // one 15° notch
constexpr int kClickSlopPx = 4;             // a press that moves less is a click
constexpr float kPickRadiusPx = 10.0f;
constexpr float kDefaultYaw = 30.0f;
constexpr float kDefaultPitch = 12.0f;
constexpr qint64 kStatsWindowMs = 500;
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
    format.setSamples(0);  // antialiasing is the renderer's (Session::antialiasing())
    format.setSwapInterval(0);
    return render::preferredFormat(format);  // 4.3 core where available, else 3.3 core
}

ViewportWidget::ViewportWidget(Session* session, QWidget* parent) : QOpenGLWidget(parent) {
    setObjectName(QStringLiteral("viewport"));
    const QSurfaceFormat format = surfaceFormat();
    // A default format set before the application existed asked for 4.3 untested; on a
    // 3.3-only machine lower it too, so the window's own contexts match the viewport's.
    if (QSurfaceFormat::defaultFormat().version() > format.version()) {
        QSurfaceFormat lowered = QSurfaceFormat::defaultFormat();
        lowered.setVersion(format.majorVersion(), format.minorVersion());
        QSurfaceFormat::setDefaultFormat(lowered);
    }
    setFormat(format);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // hover feedback over joints and bones
    setMinimumSize(320, 240);
    m_camera.yawDeg = kDefaultYaw;
    m_camera.pitchDeg = kDefaultPitch;
    m_frameTimer.setSingleShot(true);
    m_frameTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_frameTimer, &QTimer::timeout, this, qOverload<>(&QWidget::update));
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
    makeCurrent();
    QString error;
    if (m_renderer->reloadShaders(&error))
        m_error.clear();
    else
        m_error = tr("Shader reload failed (the previous shaders stay in use): %1").arg(error);
    doneCurrent();
    update();
}

ViewportWidget::~ViewportWidget() {
    cleanup();
}

void ViewportWidget::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    if (m_session) disconnect(m_session->comparison(), nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        auto redraw = [this] {
            if (!m_frameTimer.isActive()) update();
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
        connect(m_session, &Session::vsyncChanged, this, redraw);
        connect(m_session, &Session::antialiasingChanged, this, redraw);
        // The Compare heatmaps and the ghost (their values are read in paintGL).
        const Comparison* comparison = m_session->comparison();
        connect(comparison, &Comparison::resultsChanged, this, redraw);
        connect(comparison, &Comparison::ghostVisibleChanged, this, redraw);
        connect(comparison, &Comparison::autoRangeChanged, this, redraw);
        connect(comparison, &Comparison::rangeMaxChanged, this, redraw);
    }
    onCharacterChanged();
}

void ViewportWidget::onCharacterChanged() {
    m_characterDirty = true;
    m_backendDirty = true;
    // Reload keeps the view; another character is framed.
    const QString path = m_session ? m_session->characterPath() : QString();
    if (path != m_framedPath) m_needsFraming = true;
    m_framedPath = path;
    update();
}

void ViewportWidget::setCamera(const render::OrbitCamera& camera) {
    m_camera = camera;
    m_needsFraming = false;
    update();
}

void ViewportWidget::frameAll() {
    if (!m_session || !m_session->character()) return;
    const float aspect =
        static_cast<float>(deviceWidth()) / static_cast<float>(std::max(deviceHeight(), 1));
    // The whole current clip is framed, so that it stays in view while it plays.
    const core::Animation* clip = m_session->currentAnimation();
    if (clip && clip->jointCount() == m_session->character()->skeleton.jointCount()) {
        const core::Bounds bounds = core::clipBounds(*m_session->character(), *clip);
        m_camera.frameAll(bounds.min, bounds.max, aspect);
    } else {
        const render::OrbitCamera framed = render::frameCharacter(
            *m_session->character(), m_session->pose(), m_camera.yawDeg, m_camera.pitchDeg, aspect);
        m_camera.target = framed.target;
        m_camera.distance = framed.distance;
    }
    m_needsFraming = false;
    update();
}

void ViewportWidget::frameSelected() {
    if (!m_session || !m_session->character()) return;
    const core::Character& character = *m_session->character();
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
    update();
}

int ViewportWidget::samples() const {
    const int chosen = m_session ? m_session->antialiasing() : Session::kAutoAntialiasing;
    return chosen == Session::kAutoAntialiasing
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
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::cleanup,
            Qt::DirectConnection);
    m_renderer = std::make_unique<render::Renderer>();
    m_error.clear();
    if (!m_renderer->initialize(&m_error)) m_renderer.reset();
    m_characterDirty = true;
    m_backendDirty = true;
    m_glRenderer = QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    if (m_session) {
        const QSurfaceFormat f = context()->format();
        m_session->setRendererInfo(
            tr("%1 (OpenGL %2.%3)").arg(m_glRenderer).arg(f.majorVersion()).arg(f.minorVersion()));
    }
}

void ViewportWidget::cleanup() {
    if (!m_renderer) return;
    makeCurrent();
    m_renderer.reset();  // releases every GL resource while the context is current
    doneCurrent();
    m_characterDirty = true;
    m_backendDirty = true;
}

void ViewportWidget::resizeGL(int, int) {
    if (m_renderer) m_renderer->resize(deviceWidth(), deviceHeight());
}

bool ViewportWidget::syncRenderer() {
    const auto character = m_session ? m_session->character() : nullptr;
    if (m_characterDirty) {
        m_characterDirty = false;
        m_backendDirty = true;
        m_renderer->clearCharacter();
        if (character && !m_renderer->setCharacter(*character, &m_error)) return false;
        m_renderer->setTexture(m_session ? m_session->texture() : QImage());  // null: checker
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
    m_frameStart.start();  // pacing counts from here
    // The renderer's GL calls go between begin/endNativePainting(), so that QPainter
    // restores its own state afterwards for the overlay (Qt's QOpenGLWidget contract).
    QPainter painter(this);
    painter.beginNativePainting();
    if (!m_renderer) {
        glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        painter.endNativePainting();
        return paintMessage(painter, tr("OpenGL 3.3 core is not available: %1").arg(m_error));
    }
    m_renderer->resize(deviceWidth(), deviceHeight());
    if (m_session) m_session->tick();
    const bool ready = syncRenderer();
    const bool hasCharacter = ready && m_session && m_session->character();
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
    paintOverlay(painter);
    recordFrame(static_cast<double>(frame.nsecsElapsed()) * 1e-6);
    scheduleNextFrame();
}

void ViewportWidget::paintMessage(QPainter& painter, const QString& text) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void ViewportWidget::paintOverlay(QPainter& painter) {
    painter.setRenderHint(QPainter::Antialiasing);
    const core::Character& character = *m_session->character();
    const int joint = m_session->selectedJoint();
    if (joint >= 0 && m_drawn.skeleton) {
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

// --- Frame pacing and statistics -----------------------------------------------------------

void ViewportWidget::recordFrame(double frameMs) {
    const render::FrameStats& s = m_renderer->lastFrameStats();
    const bool gpuTimed = s.gpuMs >= 0.0;
    if (!m_statsClock.isValid() || m_statsFrames == 0) m_statsClock.start();
    ++m_statsFrames;
    m_sumSkin += s.skinMs;
    m_sumUpload += s.uploadMs;
    m_sumDraw += gpuTimed ? s.gpuMs : s.drawMs;
    m_sumFrame += frameMs;
    m_sumGpuTimed = gpuTimed;
    const bool continuous = m_session->isPlaying();
    const qint64 elapsed = m_statsClock.elapsed();
    if (continuous && elapsed < kStatsWindowMs) return;
    FrameStats stats;
    const double n = m_statsFrames;
    stats.fps = continuous && elapsed > 0 ? 1000.0 * n / static_cast<double>(elapsed) : 0.0;
    stats.skinningMs = m_sumSkin / n;
    stats.uploadMs = m_sumUpload / n;
    stats.drawMs = m_sumDraw / n;
    stats.frameMs = m_sumFrame / n;
    stats.gpuTimed = m_sumGpuTimed;
    m_session->setFrameStats(stats);
    qCDebug(
        lcFrames,
        "%.1f fps, frame %.2f ms (skinning %.3f, upload %.3f, draw %.2f%s), %dx%d px, %s, MSAA %d",
        stats.fps, stats.frameMs, stats.skinningMs, stats.uploadMs, stats.drawMs,
        stats.gpuTimed ? " gpu" : "", deviceWidth(), deviceHeight(),
        m_renderer->backendName().c_str(), m_renderer->samples());
    m_statsFrames = 0;
    m_sumSkin = m_sumUpload = m_sumDraw = m_sumFrame = 0.0;
}

void ViewportWidget::scheduleNextFrame() {
    if (!m_session || !m_session->isPlaying()) return;
    int intervalMs = 0;  // vsync off: draw again as soon as the event loop allows
    if (m_session->vsync()) {
        const double hz = screen() ? screen()->refreshRate() : 60.0;
        // One refresh period from the start of this frame, not from its end: otherwise the
        // frame's own time adds to every period (a 10 ms frame at 60 Hz gave 38 fps).
        const auto period = static_cast<qint64>(std::floor(1000.0 / std::max(hz, 1.0)));
        intervalMs = static_cast<int>(std::max<qint64>(0, period - m_frameStart.elapsed()));
    }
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
    if (!m_session || !m_session->character()) return {-1, -1};
    if (vertex < 0 || vertex >= m_session->character()->mesh.vertexCount()) return {-1, -1};
    // The one vertex (the marker follows it every frame): not the whole mesh on the CPU.
    const glm::vec3 p =
        m_camera.project(m_session->deformedVertex(vertex), deviceWidth(), deviceHeight());
    const double dpr = devicePixelRatioF();
    return {p.x / dpr, p.y / dpr};
}

int ViewportWidget::jointAt(const QPoint& position) const {
    if (!m_session || !m_session->character() || !m_session->isSkeletonVisible()) return -1;
    const float radius = kPickRadiusPx * static_cast<float>(devicePixelRatioF());
    return picking::pickJointOrBone(m_session->character()->skeleton, m_session->pose(), m_camera,
                                    toDevice(position), deviceWidth(), deviceHeight(), radius);
}

int ViewportWidget::vertexAt(const QPoint& position) const {
    if (!m_session || !m_session->character()) return -1;
    const picking::Ray ray =
        picking::rayThroughPixel(m_camera, toDevice(position), deviceWidth(), deviceHeight());
    return picking::pickVertex(m_session->deformedPositions(),
                               m_session->character()->mesh.triangles(), ray);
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
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPoint position = event->position().toPoint();
    if (m_dragButton == Qt::NoButton) return updateHover(position);
    if ((position - m_pressPosition).manhattanLength() > kClickSlopPx) m_dragged = true;
    if (!m_dragged) return;
    const QPoint delta = position - m_lastPosition;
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
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != m_dragButton) return;
    if (!m_dragged && m_dragButton == Qt::LeftButton) pick(event->position().toPoint());
    m_dragButton = Qt::NoButton;
}

void ViewportWidget::updateHover(const QPoint& position) {
    // A pointing hand and the joint's name over what a click would select.
    const int joint = jointAt(position);
    if (joint == m_hoveredJoint) return;
    m_hoveredJoint = joint;
    setCursor(joint >= 0 ? Qt::PointingHandCursor : Qt::ArrowCursor);
    if (joint >= 0 && m_session && m_session->character())
        setToolTip(QStringLiteral("%1 #%2")
                       .arg(jointName(m_session->character()->skeleton, joint))
                       .arg(joint));
    else
        setToolTip(QString());
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    const float steps = static_cast<float>(event->angleDelta().y()) / 120.0f;
    if (steps == 0.0f) return;
    m_camera.zoom(std::pow(kZoomPerWheelStep, steps));
    m_needsFraming = false;
    update();
    event->accept();
}

void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && m_session) {
        m_session->setSelectedVertex(-1);
        m_session->setSelectedJoint(-1);
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

}  // namespace ui
