#include "render/offscreen.h"

#include <QSaveFile>

#include <QElapsedTimer>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <utility>
#include <vector>

#include "core/skinning/seed_form.h"
#include "render/context_format.h"
#include "render/framing.h"
#include "render/internal/gl.h"
#include "render/joint_labels.h"
#include "render/renderer.h"

namespace render {
namespace {

QString contextError(const QString& why) {
    return QStringLiteral("cannot create an OpenGL 3.3 context: ") + why;
}

// 4.3 core where the machine has it (compute shaders), else 3.3 core.
QSurfaceFormat requestedFormat() {
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    return preferredFormat(format);
}

// Renders options.repeat frames into the bound framebuffer; fills options.stats with
// averages.
bool renderFrames(Renderer& renderer, const core::Pose& pose, const RenderOptions& options,
                  const OrbitCamera& camera, QString* error) {
    FrameStats sum;
    const int frames = std::max(options.repeat, 1);
    // With repeat > 1 one extra first frame warms up (lazy shader builds, first uploads)
    // and is not averaged: the numbers are steady-state frames.
    const int first = frames > 1 ? -1 : 0;
    for (int i = first; i < frames; ++i) {
        QElapsedTimer t;
        t.start();
        if (!renderer.draw(pose, options.draw, camera)) {
            if (error) *error = renderer.errorString();
            return false;
        }
        internal::gl()->glFinish();  // llvmpipe works deferred: time the real frame
        const double frameMs = static_cast<double>(t.nsecsElapsed()) * 1e-6;
        const double gpu = renderer.waitGpuTime();
        if (i < 0) continue;
        const FrameStats& s = renderer.lastFrameStats();
        sum.skinMs += s.skinMs;
        sum.uploadMs += s.uploadMs;
        sum.drawMs += s.drawMs;
        sum.gpuMs = gpu < 0 ? -1.0 : (sum.gpuMs < 0 ? 0.0 : sum.gpuMs) + gpu;
        sum.frameMs += frameMs;
    }
    if (options.stats) {
        const double n = frames;
        *options.stats = {sum.skinMs / n,  sum.uploadMs / n,
                          sum.drawMs / n,  sum.gpuMs < 0 ? -1.0 : sum.gpuMs / n,
                          sum.frameMs / n, 0.0,
                          frames};  // fps: the viewport's only
    }
    return true;
}

// Every joint's name beside it, over the finished image (as the viewport paints them).
void paintJointNames(const core::Character& character, const core::Pose& pose,
                     const OrbitCamera& camera, int selected, QImage& image) {
    std::vector<QString> names;
    std::vector<glm::vec3> positions;
    for (int j = 0; j < pose.jointCount(); ++j) {
        names.push_back(QString::fromStdString(character.skeleton.name(j)));
        positions.push_back(
            camera.project(pose.positions[size_t(j)], image.width(), image.height()));
    }
    JointLabels labels;
    labels.setNames(std::move(names));
    QPainter painter(&image);
    labels.paint(painter, positions, selected, 1.0);
}

bool renderInCurrentContext(const core::Character& character, const core::Pose& pose,
                            const RenderOptions& options, QImage& out, QString* error) {
    const QSize size = options.size.isValid() ? options.size : QSize(960, 720);
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::Depth);
    format.setSamples(std::max(options.samples, 0));
    auto fbo = std::make_unique<QOpenGLFramebufferObject>(size, format);
    if (!fbo->isValid() && format.samples() > 0) {  // a driver without multisampled FBOs
        format.setSamples(0);
        fbo = std::make_unique<QOpenGLFramebufferObject>(size, format);
    }
    if (!fbo->isValid() || !fbo->bind()) {
        if (error)
            *error = QStringLiteral("cannot create a %1x%2 framebuffer")
                         .arg(size.width())
                         .arg(size.height());
        return false;
    }
    Renderer renderer;
    // Backend first: setCharacter() then prepares that one (a mesh the GPU path cannot
    // carry still renders with a CPU backend).
    const bool ready = renderer.initialize(error) && renderer.setTexture(options.texture) &&
                       renderer.setBackend(options.backend, character, error) &&
                       renderer.setCharacter(character, error);
    if (!ready) return false;
    renderer.resize(size.width(), size.height());
    const float aspect = static_cast<float>(size.width()) / static_cast<float>(size.height());
    const OrbitCamera camera =
        options.camera ? *options.camera
                       : frameCharacter(character, pose, options.yawDeg, options.pitchDeg, aspect);
    if (!renderFrames(renderer, pose, options, camera, error)) return false;
    out = fbo->toImage(true).convertToFormat(QImage::Format_RGB32);  // resolves MSAA
    fbo->release();
    if (options.jointNames)
        paintJointNames(character, pose, camera, options.draw.selectedJoint, out);
    renderer.cleanup();
    return true;
}

}  // namespace

OffscreenContext::OffscreenContext() = default;

OffscreenContext::~OffscreenContext() {
    if (m_context) m_context->doneCurrent();
}

bool OffscreenContext::create(QString* error) {
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
        if (error) *error = contextError(QStringLiteral("no QGuiApplication"));
        return false;
    }
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(requestedFormat());
    m_surface->create();
    m_context = std::make_unique<QOpenGLContext>();
    m_context->setFormat(requestedFormat());
    QString why;
    if (!m_surface->isValid())
        why = QStringLiteral("the platform '%1' gives no offscreen surface")
                  .arg(QGuiApplication::platformName());
    else if (!m_context->create())
        why =
            QStringLiteral("the platform '%1' has no OpenGL").arg(QGuiApplication::platformName());
    else if (!m_context->makeCurrent(m_surface.get()))
        why = QStringLiteral("cannot make the context current");
    else if (!internal::hasCurrentContext())
        why = QStringLiteral("got %1 only").arg(description());
    if (why.isEmpty()) return true;
    if (error) *error = contextError(why);
    m_context.reset();
    return false;
}

bool OffscreenContext::makeCurrent() {
    return m_context && m_context->makeCurrent(m_surface.get());
}

void OffscreenContext::doneCurrent() {
    if (m_context) m_context->doneCurrent();
}

QString OffscreenContext::description() const {
    if (!m_context) return QStringLiteral("no context");
    const QSurfaceFormat f = m_context->format();
    QString text = QStringLiteral("OpenGL %1.%2%3")
                       .arg(f.majorVersion())
                       .arg(f.minorVersion())
                       .arg(f.profile() == QSurfaceFormat::CoreProfile ? " core" : "");
    if (QOpenGLContext::currentContext() == m_context.get()) {
        auto* fn = m_context->functions();
        text += QStringLiteral(", %1 %2").arg(
            reinterpret_cast<const char*>(fn->glGetString(GL_VENDOR)),
            reinterpret_cast<const char*>(fn->glGetString(GL_RENDERER)));
    }
    return text;
}

OrbitCamera frameCharacter(const core::Character& character, const core::Pose& pose, float yawDeg,
                           float pitchDeg, float aspect) {
    const size_t n = static_cast<size_t>(character.mesh.vertexCount());
    std::vector<glm::vec3> positions(n);
    core::Report report;
    auto cpu = core::makeCpuLbsSeedBackend();
    OrbitCamera camera;
    camera.yawDeg = yawDeg;
    camera.pitchDeg = pitchDeg;
    if (n == 0 || !cpu->prepare(character, report) || !cpu->skin(pose, positions, {})) {
        camera.frameAll(character.mesh.boundsMin(), character.mesh.boundsMax(), aspect);
        return camera;
    }
    PointFraming framing(camera, aspect);
    framing.add(positions);
    if (!framing.applyTo(camera)) camera.frameAll(positions[0], positions[0], aspect);
    return camera;
}

bool savePng(const QImage& image, const QString& path, QString* error) {
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit()) return true;
    if (error) *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return false;
}

bool renderToImage(const core::Character& character, const core::Pose& pose,
                   const RenderOptions& options, QImage& out, QString* error) {
    if (internal::hasCurrentContext())
        return renderInCurrentContext(character, pose, options, out, error);
    OffscreenContext context;
    if (!context.create(error)) return false;
    return renderInCurrentContext(character, pose, options, out, error);
}

}  // namespace render
