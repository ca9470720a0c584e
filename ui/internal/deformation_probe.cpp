#include "ui/internal/deformation_probe.h"

#include <QOpenGLContext>
#include <QSurface>
#include <span>
#include <utility>

#include "core/report.h"
#include "render/offscreen.h"

namespace ui::internal {

namespace {

// Makes `context` current for the scope and gives the thread back the context (and
// surface) that was current before, or none.
class CurrentContextScope {
public:
    explicit CurrentContextScope(render::OffscreenContext& context)
        : m_previous(QOpenGLContext::currentContext()),
          m_previousSurface(m_previous ? m_previous->surface() : nullptr) {
        m_ok = context.makeCurrent();
        m_context = &context;
    }
    ~CurrentContextScope() {
        m_context->doneCurrent();
        if (m_previous && m_previousSurface) m_previous->makeCurrent(m_previousSurface);
    }
    CurrentContextScope(const CurrentContextScope&) = delete;
    CurrentContextScope& operator=(const CurrentContextScope&) = delete;
    bool ok() const { return m_ok; }

private:
    QOpenGLContext* m_previous;
    QSurface* m_previousSurface;
    render::OffscreenContext* m_context = nullptr;
    bool m_ok = false;
};

}  // namespace

DeformationProbe::DeformationProbe(const core::BackendRegistry& registry) : m_registry(registry) {}

DeformationProbe::~DeformationProbe() {
    releaseBackends();
}

void DeformationProbe::releaseBackends() {
    m_refusals.clear();
    if (m_backends.empty()) return;
    if (m_gl) {
        CurrentContextScope scope(*m_gl);  // GPU backends free their GL objects in it
        m_backends.clear();
    } else {
        m_backends.clear();
    }
}

void DeformationProbe::setCharacter(std::shared_ptr<const core::Character> character) {
    if (character == m_character) return;
    releaseBackends();
    m_character = std::move(character);
}

bool DeformationProbe::isGpu(const std::string& name) const {
    const core::BackendInfo* info = m_registry.find(name);
    return info && info->device == core::SkinningDevice::Gpu;
}

bool DeformationProbe::ensureContext(QString* error) {
    if (m_gl) return true;
    auto gl = std::make_unique<render::OffscreenContext>();
    // create() leaves the new context current: restore the caller's afterwards.
    QOpenGLContext* previous = QOpenGLContext::currentContext();
    QSurface* previousSurface = previous ? previous->surface() : nullptr;
    const bool created = gl->create(error);
    if (created) gl->doneCurrent();
    if (previous && previousSurface) previous->makeCurrent(previousSurface);
    if (!created) return false;
    m_gl = std::move(gl);
    return true;
}

core::SkinningBackend* DeformationProbe::backendFor(const std::string& name, QString* error) {
    if (auto found = m_backends.find(name); found != m_backends.end()) return found->second.get();
    if (auto refused = m_refusals.find(name); refused != m_refusals.end()) {
        if (error) *error = refused->second;
        return nullptr;
    }
    std::unique_ptr<core::SkinningBackend> backend = m_registry.create(name);
    if (!backend) {
        if (error)
            *error = QStringLiteral("unknown backend \"%1\"").arg(QString::fromStdString(name));
        return nullptr;
    }
    core::Report report;
    const bool prepared = backend->prepare(*m_character, report);
    if (!prepared) {
        const QString why = QString::fromStdString(report.text());
        m_refusals[name] = why;
        if (error) *error = why;
        return nullptr;
    }
    return (m_backends[name] = std::move(backend)).get();
}

bool DeformationProbe::deform(const std::string& name, const core::Pose& pose,
                              std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals,
                              QString* error) {
    if (!m_character) {
        if (error) *error = QStringLiteral("no character is loaded");
        return false;
    }
    const bool gpu = isGpu(name);
    if (gpu && !ensureContext(error)) return false;
    std::unique_ptr<CurrentContextScope> scope;
    if (gpu) {
        scope = std::make_unique<CurrentContextScope>(*m_gl);
        if (!scope->ok()) {
            if (error)
                *error = QStringLiteral("cannot make the comparison's OpenGL context current");
            return false;
        }
    }
    core::SkinningBackend* backend = backendFor(name, error);
    if (!backend) return false;
    const auto count = static_cast<std::size_t>(m_character->mesh.vertexCount());
    positions.resize(count);
    if (normals) normals->resize(count);
    if (!backend->skin(pose, positions,
                       normals ? std::span<glm::vec3>(*normals) : std::span<glm::vec3>())) {
        if (error)
            *error =
                QStringLiteral("%1 could not deform the pose").arg(QString::fromStdString(name));
        return false;
    }
    return true;
}

}  // namespace ui::internal
