#include "render/renderer.h"

#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QSurface>
#include <algorithm>

#include "core/skinning_job.h"
#include "render/gpu_backends.h"
#include "render/internal/gl.h"

namespace render {
namespace {

double msSince(const QElapsedTimer& t) { return static_cast<double>(t.nsecsElapsed()) * 1e-6; }

// Key light above-left of the viewer, so relief reads the way it does in most 3D tools.
glm::vec3 keyLightDirection(const OrbitCamera& camera) {
    return glm::normalize(-camera.forward() * 0.8f + camera.up() * 0.7f - camera.right() * 0.45f);
}

}  // namespace

Renderer::Renderer() = default;

Renderer::~Renderer() {
    QObject::disconnect(m_destroyConnection);
    if (internal::hasCurrentContext()) cleanup();
}

void Renderer::cleanupOnDestroy(QOpenGLContext* context, QSurface* surface) {
    QObject::disconnect(m_destroyConnection);
    m_destroyConnection = QObject::connect(context, &QOpenGLContext::aboutToBeDestroyed, [this, context, surface] {
        if (context->makeCurrent(surface)) cleanup();
    });
}

bool Renderer::initialize(QString* error) {
    if (!internal::hasCurrentContext()) {
        m_error = QStringLiteral("render::Renderer: no current OpenGL 3.3 core context");
        if (error) *error = m_error;
        return false;
    }
    cleanup();
    m_texture.create(checkerImage());
    m_timer.create();
    // Build the default variants now so a broken shader shows at start-up, not mid-session.
    for (bool gpu : {true, false}) {
        SkinnerVariant v;
        v.gpuSkinning = gpu;
        if (!program(v)) {
            if (error) *error = m_error;
            m_programs.clear();
            return false;
        }
    }
    m_initialized = true;
    return true;
}

void Renderer::cleanup() {
    m_programs.clear();
    m_skeleton.release();
    m_mesh.release();
    m_joints.release();
    m_texture.release();
    m_timer.release();
    m_cpuBackend.reset();  // CPU backends hold no GL state; destroyed with the rest anyway
    m_initialized = false;
}

bool Renderer::setCharacter(const core::Character& character, QString* error) {
    clearCharacter();
    m_jointCount = character.skeleton.jointCount();
    m_bindOrientations = character.bindPose.orientations;
    m_normalRotations.assign(m_bindOrientations.size(), glm::quat(1, 0, 0, 0));
    const size_t n = static_cast<size_t>(character.mesh.vertexCount());
    m_positions.assign(n, glm::vec3(0.0f));
    m_normals.assign(n, glm::vec3(0.0f, 1.0f, 0.0f));
    const bool ok = m_mesh.create(character.mesh, error) && m_joints.create(m_jointCount, error) &&
                    m_skeleton.create(character.skeleton.parents(), error) &&
                    setBackend(m_backendName, character, error);
    if (!ok) clearCharacter();
    return ok;
}

void Renderer::clearCharacter() {
    m_mesh.release();
    m_joints.release();
    m_skeleton.release();
    m_cpuBackend.reset();
    m_jointCount = 0;
    // Cached programs stay: GPU variants are keyed by MAX_JOINTS, so one built for another
    // joint count is never picked for this character by mistake.
}

bool Renderer::setBackend(const std::string& name, const core::Character& character, QString* error) {
    const core::BackendRegistry registry = allBackends();
    const core::BackendInfo* info = registry.find(name);
    if (!info) {
        if (error) *error = QStringLiteral("unknown backend '%1'").arg(QString::fromStdString(name));
        return false;
    }
    std::unique_ptr<core::SkinningBackend> cpu;
    if (info->device == core::SkinningDevice::Cpu) {
        cpu = registry.create(name);
        core::Report report;
        if (!cpu->prepare(character, report)) {
            if (error) *error = QString::fromStdString(report.text());
            return false;
        }
    }
    // Only gpu-lbs-seed exists on the GPU so far; it is drawn by the GPU_SKINNING variant,
    // which carries kGpuInfluences slots: refuse rather than drop influences silently.
    if (!cpu && character.mesh.influencesPerVertex() > kGpuInfluences) {
        if (error)
            *error = QStringLiteral("%1 supports up to %2 influences per vertex, the mesh has %3")
                         .arg(QString::fromStdString(name)).arg(kGpuInfluences).arg(character.mesh.influencesPerVertex());
        return false;
    }
    m_cpuBackend = std::move(cpu);
    m_backendName = name;
    return true;
}

bool Renderer::setTexture(const QImage& image) {
    if (!internal::hasCurrentContext()) return false;
    return m_texture.create(image.isNull() ? checkerImage() : image);
}

bool Renderer::reloadShaders(QString* error) {
    // Build every cached variant anew into temporaries; swap only if all succeed.
    std::vector<CachedProgram> fresh;
    for (const CachedProgram& c : m_programs) {
        CachedProgram next{c.variant, {}};
        if (!buildSkinnerProgram(c.variant, next.program, error)) return false;
        fresh.push_back(std::move(next));
    }
    m_programs = std::move(fresh);
    return true;
}

void Renderer::resize(int width, int height) {
    m_width = std::max(width, 1);
    m_height = std::max(height, 1);
}

ShaderProgram* Renderer::program(const SkinnerVariant& variant) {
    for (CachedProgram& c : m_programs)
        if (c.variant == variant) return &c.program;
    CachedProgram entry{variant, {}};
    if (!buildSkinnerProgram(variant, entry.program, &m_error)) {
        qWarning("render::Renderer: %s", qPrintable(m_error));
        return nullptr;
    }
    m_programs.push_back(std::move(entry));
    return &m_programs.back().program;
}

bool Renderer::skinFrame(const core::Pose& pose) {
    QElapsedTimer t;
    t.start();
    if (m_cpuBackend) {
        if (!m_cpuBackend->skin(pose, m_positions, m_normals)) {
            m_error = QStringLiteral("backend %1 failed to skin").arg(QString::fromStdString(m_backendName));
            return false;
        }
        m_stats.skinMs = msSince(t);
        t.restart();
        m_mesh.uploadDeformed(m_positions, m_normals);
        m_stats.uploadMs = msSince(t);
        return true;
    }
    // GPU skinning: the CPU part is the joint block (normal rotations + one buffer write).
    core::computeNormalRotations(pose.orientations, m_bindOrientations, m_normalRotations);
    m_joints.update(pose, m_normalRotations);
    m_stats.skinMs = msSince(t);
    m_stats.uploadMs = 0.0;
    return true;
}

void Renderer::setFrameUniforms(const ShaderProgram& p, const DrawOptions& o, const OrbitCamera& c) const {
    const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
    p.bind();
    p.setUniform("u_viewProj", c.projection(aspect) * c.view());
    p.setUniform("u_eye", c.eye());
    p.setUniform("u_lightDir", keyLightDirection(c));
    p.setUniform("u_joint", o.weightJoint);
    p.setUniform("u_lit", o.lit ? 1 : 0);
    p.setUniform("u_lineColor", glm::vec4(0.04f, 0.05f, 0.07f, 0.45f));
}

bool Renderer::drawMesh(const DrawOptions& options, const OrbitCamera& camera) {
    auto* f = internal::gl();
    SkinnerVariant variant;
    variant.gpuSkinning = !m_cpuBackend;
    variant.maxJoints = m_joints.capacity();
    variant.mode = options.mode;
    ShaderProgram* fill = program(variant);
    if (!fill) return false;  // m_error has the compiler's message
    const bool wire = options.mode == DisplayMode::Wireframe;
    setFrameUniforms(*fill, options, camera);
    if (variant.gpuSkinning) m_joints.bind();
    m_texture.bind(0);
    m_mesh.bind();
    if (wire) {
        // Push the faces back a little so the edges drawn at the same depth win.
        f->glEnable(GL_POLYGON_OFFSET_FILL);
        f->glPolygonOffset(1.0f, 1.0f);
    }
    m_mesh.drawTriangles();
    f->glDisable(GL_POLYGON_OFFSET_FILL);
    if (wire) {
        variant.wireframePass = true;
        if (ShaderProgram* edges = program(variant)) {
            setFrameUniforms(*edges, options, camera);
            // Translucent edges: dense meshes stay readable instead of turning black.
            f->glEnable(GL_BLEND);
            f->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            m_mesh.bind();
            m_mesh.drawEdges();
            f->glDisable(GL_BLEND);
        }
    }
    VertexArray::unbind();
    return true;
}

bool Renderer::draw(const core::Pose& pose, const DrawOptions& options, const OrbitCamera& camera) {
    auto* f = internal::gl();
    if (!f || !m_initialized) return false;
    m_timer.collect(false);
    f->glViewport(0, 0, m_width, m_height);
    f->glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!hasCharacter()) return true;  // an empty viewport is not an error
    if (pose.jointCount() != m_jointCount) {
        m_error = QStringLiteral("pose has %1 joints, the character %2").arg(pose.jointCount()).arg(m_jointCount);
        return false;
    }
    m_error.clear();
    f->glEnable(GL_DEPTH_TEST);
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_CULL_FACE);  // open meshes and inverted windings must still show
    if (!skinFrame(pose)) return false;
    QElapsedTimer t;
    t.start();
    m_timer.begin();
    const bool drawn = drawMesh(options, camera);
    if (options.skeleton) {
        const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
        const float size = options.jointSizePx > 0 ? options.jointSizePx : std::max(7.0f, m_height / 60.0f);
        m_skeleton.draw(pose, options.selectedJoint, camera.projection(aspect) * camera.view(),
                        glm::vec2(m_width, m_height), size);
    }
    m_timer.end();
    m_stats.drawMs = msSince(t);
    m_stats.gpuMs = m_timer.lastMs();
    m_stats.frames = 1;
    internal::checkGlError("render::Renderer::draw()");
    return drawn;
}

glm::vec3 Renderer::projectJoint(const core::Pose& pose, int joint, const OrbitCamera& camera) const {
    if (joint < 0 || joint >= pose.jointCount()) return {0.0f, 0.0f, -1.0f};
    return camera.project(pose.positions[static_cast<size_t>(joint)], m_width, m_height);
}

int Renderer::pickJoint(const core::Pose& pose, const OrbitCamera& camera, const glm::vec2& pixel,
                        float radiusPx) const {
    int best = -1;
    float bestDepth = 2.0f;
    for (int j = 0; j < pose.jointCount(); ++j) {
        const glm::vec3 p = projectJoint(pose, j, camera);
        if (p.z < 0.0f || p.z > 1.0f) continue;
        const glm::vec2 d = glm::vec2(p) - pixel;
        if (glm::dot(d, d) <= radiusPx * radiusPx && p.z < bestDepth) {
            best = j;
            bestDepth = p.z;
        }
    }
    return best;
}

}  // namespace render
