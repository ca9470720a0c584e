#include "render/renderer.h"

#include "core/mesh_stats.h"
#include "render/color_ramps.h"

#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QSurface>
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

#include "render/gpu_backends.h"
#include "render/internal/gl.h"

namespace render {
namespace {

double msSince(const QElapsedTimer& t) {
    return static_cast<double>(t.nsecsElapsed()) * 1e-6;
}

// Key light above-left of the viewer, so relief reads the way it does in most 3D tools.
glm::vec3 keyLightDirection(const OrbitCamera& camera) {
    return glm::normalize(-camera.forward() * 0.8f + camera.up() * 0.7f - camera.right() * 0.45f);
}

// The widest a bone's octahedron gets, as a fraction of the character's size: a 1.8 m
// body's shins and thighs stay inside the legs (and the root-to-hips bone of a rig rooted
// on the floor a spike between them).
constexpr float kMaxBoneHalfWidth = 0.016f;
// Joint axis lengths, as fractions of the character's size: for a joint without bones, and
// the longest (a root on the floor would otherwise get half its bone to the hips).
constexpr float kJointAxisFallback = 0.05f;
constexpr float kJointAxisMax = 0.08f;

// The largest side of the box around the bind-pose mesh and joints (what the grid is
// spaced for); 1 m for an empty character.
float characterSize(const core::Character& character) {
    glm::vec3 lo = character.mesh.boundsMin(), hi = character.mesh.boundsMax();
    if (character.mesh.vertexCount() == 0) lo = hi = glm::vec3(0.0f);
    for (const glm::vec3& p : character.bindPose.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 extent = hi - lo;
    const float size = std::max({extent.x, extent.y, extent.z});
    return size > 0.0f ? size : 1.0f;
}

}  // namespace

Renderer::Renderer() = default;

Renderer::~Renderer() {
    QObject::disconnect(m_destroyConnection);
    if (internal::hasCurrentContext()) cleanup();
}

void Renderer::cleanupOnDestroy(QOpenGLContext* context, QSurface* surface) {
    QObject::disconnect(m_destroyConnection);
    m_destroyConnection =
        QObject::connect(context, &QOpenGLContext::aboutToBeDestroyed, [this, context, surface] {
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
    // Build the streamed variant now so a broken shader shows at start-up, not mid-session
    // (a GPU backend's variant is built when it is selected).
    if (!program(SkinnerVariant{})) {
        if (error) *error = m_error;
        m_programs.clear();
        return false;
    }
    m_initialized = true;
    return true;
}

void Renderer::cleanup() {
    m_programs.clear();
    m_skeleton.release();
    m_ghost.release();
    m_grid.release();
    m_jointAxes.release();
    m_gizmo.release();
    m_mesh.release();
    m_multisample.release();
    m_texture.release();
    m_timer.release();
    m_gpuBackend = nullptr;
    m_backend.reset();  // a GPU backend releases its GL objects in this context
    m_backendPrepared = false;
    m_initialized = false;
}

bool Renderer::setCharacter(const core::Character& character, QString* error) {
    clearCharacter();
    m_jointCount = character.skeleton.jointCount();
    m_jointColors = jointColors(character.skeleton.parents());
    const std::span<const int> parents = character.skeleton.parents();
    m_parents.assign(parents.begin(), parents.end());
    m_characterSize = characterSize(character);
    m_gridSpacing = render::gridSpacing(m_characterSize);
    if (m_jointColors.size() > size_t(kJointColorTableSize))
        m_jointColors.resize(kJointColorTableSize);
    const size_t n = static_cast<size_t>(character.mesh.vertexCount());
    m_positions.assign(n, glm::vec3(0.0f));
    m_normals.assign(n, glm::vec3(0.0f, 1.0f, 0.0f));
    std::vector<int> influenced;
    for (const core::JointWeightStats& stats :
         core::jointWeightStats(character.mesh, character.skeleton.jointCount()))
        influenced.push_back(stats.vertexCount);
    if (!m_mesh.create(character.mesh, error) ||
        !m_skeleton.create(character.skeleton.parents(), kMaxBoneHalfWidth * m_characterSize,
                           influenced, error)) {
        clearCharacter();
        return false;
    }
    // A backend that cannot deform this character (say, the palette on a mesh whose local
    // positions disagree with the bind pose) leaves the character loaded: draw() reports
    // it until setBackend() picks one that can.
    if (!m_backend) return true;
    m_backendPrepared = prepareBackend(*m_backend, character, error);
    return m_backendPrepared;
}

void Renderer::clearCharacter() {
    m_ghost.release();  // it draws the mesh's edge buffer
    m_mesh.release();
    m_skeleton.release();
    m_jointAxes.release();  // sized for the old skeleton
    m_backendPrepared = false;
    m_jointCount = 0;
    // Cached programs stay: GPU variants are keyed by MAX_JOINTS, so one built for another
    // joint count is never picked for this character by mistake.
}

bool Renderer::prepareBackend(core::SkinningBackend& backend, const core::Character& character,
                              QString* error) {
    if (backend.info().device == core::SkinningDevice::Gpu) {
        // Drawn from the renderer's own buffers: the deformer only, no read-back objects.
        auto* gpu = dynamic_cast<GpuSkinningBackend*>(&backend);
        if (!gpu) {
            if (error)
                *error = QStringLiteral("%1: not a drawable GPU backend")
                             .arg(QString::fromStdString(backend.info().name));
            return false;
        }
        return gpu->prepareForDrawing(character, error);
    }
    core::Report report;
    if (backend.prepare(character, report)) return true;
    if (error) *error = QString::fromStdString(report.text());
    return false;
}

bool Renderer::setBackend(std::unique_ptr<core::SkinningBackend> backend,
                          const core::Character& character, QString* error) {
    if (!backend) {
        if (error) *error = QStringLiteral("no backend");
        return false;
    }
    if (!prepareBackend(*backend, character, error)) return false;
    m_backend = std::move(backend);
    m_gpuBackend = m_backend->info().device == core::SkinningDevice::Gpu
                       ? static_cast<GpuSkinningBackend*>(m_backend.get())
                       : nullptr;
    m_backendPrepared = true;
    return true;
}

bool Renderer::setBackend(const std::string& name, const core::Character& character,
                          QString* error) {
    std::unique_ptr<core::SkinningBackend> backend = allBackends().create(name);
    if (!backend) {
        if (error)
            *error = QStringLiteral("unknown backend '%1'").arg(QString::fromStdString(name));
        return false;
    }
    return setBackend(std::move(backend), character, error);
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
    if (!m_gpuBackend) {
        if (!m_backend->skin(pose, m_positions, m_normals, core::NormalLength::Unnormalised)) {
            m_error = QStringLiteral("backend %1 failed to skin")
                          .arg(QString::fromStdString(backendName()));
            return false;
        }
        m_stats.skinMs = msSince(t);
        t.restart();
        m_mesh.uploadDeformed(m_positions, m_normals);
        m_stats.uploadMs = msSince(t);
        return true;
    }
    // GPU skinning: the CPU part is the joint block or the matrices (one buffer write);
    // compute then fills the stream buffer, ordered before the draw reads it.
    GpuDeformer& gpu = m_gpuBackend->deformer();
    if (!gpu.update(pose) ||
        !gpu.dispatch(m_mesh.deformedBuffer(), true, GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT)) {
        m_error =
            QStringLiteral("backend %1 failed to skin").arg(QString::fromStdString(backendName()));
        return false;
    }
    m_stats.skinMs = msSince(t);
    m_stats.uploadMs = 0.0;
    return true;
}

void Renderer::setFrameUniforms(const ShaderProgram& p, const DrawOptions& o,
                                const OrbitCamera& c) const {
    const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
    p.bind();
    p.setUniform("u_viewProj", c.projection(aspect) * c.view());
    p.setUniform("u_eye", c.eye());
    p.setUniform("u_lightDir", keyLightDirection(c));
    p.setUniform("u_joint", o.weightJoint);
    if (o.mode == DisplayMode::Dominant) {
        p.setUniform("u_jointColors", std::span<const glm::vec3>(m_jointColors));
        p.setUniform("u_jointColorCount", static_cast<int>(m_jointColors.size()));
    }
    p.setUniform("u_lit", o.lit ? 1 : 0);
    p.setUniform("u_lineColor", glm::vec4(0.04f, 0.05f, 0.07f, 0.45f));
}

// This frame's scalar field and ghost positions, uploaded where their versions changed. A
// missing or mis-sized one is just not drawn; false (m_error) when the ghost's program
// does not build.
bool Renderer::uploadOverlays(const DrawOptions& options, bool& hasScalars, bool& hasGhost) {
    QElapsedTimer t;
    t.start();
    hasScalars = options.mode == DisplayMode::Scalar &&
                 m_mesh.setScalars(options.scalars, options.scalarVersion);
    hasGhost = false;
    if (!options.ghostPositions.empty()) {
        if (!m_ghost.isCreated() && !m_ghost.create(m_mesh, &m_error)) {
            qWarning("render::Renderer: %s", qPrintable(m_error));
            return false;
        }
        hasGhost = m_ghost.setPositions(options.ghostPositions, options.ghostVersion);
    }
    m_stats.uploadMs += msSince(t);
    return true;
}

void Renderer::setScalarUniforms(const ShaderProgram& p, const DrawOptions& o,
                                 bool hasScalars) const {
    p.setUniform("u_hasScalars", hasScalars ? 1 : 0);
    p.setUniform("u_scalarRange", glm::vec2(o.scalarMin, o.scalarMax));
    p.setUniform("u_scalarRamp", o.scalarRamp == ScalarRamp::Diverging ? 1 : 0);
}

bool Renderer::drawMesh(const DrawOptions& options, const OrbitCamera& camera) {
    auto* f = internal::gl();
    bool hasScalars = false, hasGhost = false;
    if (!uploadOverlays(options, hasScalars, hasGhost)) return false;
    SkinnerVariant variant;
    if (m_gpuBackend) variant.skinning = m_gpuBackend->deformer().shaderDefines();
    variant.mode = options.mode;
    ShaderProgram* fill = program(variant);
    if (!fill) return false;  // m_error has the compiler's message
    const bool wire = options.mode == DisplayMode::Wireframe;
    setFrameUniforms(*fill, options, camera);
    if (options.mode == DisplayMode::Scalar) setScalarUniforms(*fill, options, hasScalars);
    if (variant.skinsInShader()) m_gpuBackend->deformer().bindBlocks();
    m_texture.bind(0);
    m_mesh.bind();
    if (wire || hasGhost) {
        // Push the faces back a little so the edges drawn at the same depth win (the mesh's
        // own, and the ghost's where both deformations agree).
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
    if (hasGhost) {
        const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
        m_ghost.draw(camera.projection(aspect) * camera.view(), options.ghostColor);
    }
    return true;
}

OverlayView Renderer::overlayView(const OrbitCamera& camera) const {
    const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
    return {camera.projection(aspect) * camera.view(), glm::vec2(m_width, m_height), camera.eye(),
            keyLightDirection(camera)};
}

void Renderer::drawSkeleton(const core::Pose& pose, const DrawOptions& options,
                            const OrbitCamera& camera) {
    const float size =
        options.jointSizePx > 0 ? options.jointSizePx : std::max(7.0f, m_height / 60.0f);
    m_skeleton.draw(pose, options.selectedJoint, overlayView(camera), size);
}

// The orientation aids this frame asks for, made at their first use (the grid's lines
// again when the character's size changed its spacing). False (m_error) when a shader
// does not build.
bool Renderer::createAids(const DrawOptions& options) {
    bool ok = !options.grid || m_grid.create(m_gridSpacing, &m_error);
    if (ok && options.jointAxes && !m_jointAxes.isCreated())
        ok = m_jointAxes.create(m_parents, kJointAxisFallback * m_characterSize,
                                kJointAxisMax * m_characterSize, &m_error);
    if (ok && options.axisGizmo && !m_gizmo.isCreated()) ok = m_gizmo.create(&m_error);
    if (!ok) qWarning("render::Renderer: %s", qPrintable(m_error));
    return ok;
}

void Renderer::drawGrid(const core::Pose& pose, const OrbitCamera& camera) {
    // Under the middle of the posed joints, so that a clip that travels keeps its floor.
    glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    for (const glm::vec3& p : pose.positions) {
        lo = glm::min(lo, glm::vec2(p.x, p.z));
        hi = glm::max(hi, glm::vec2(p.x, p.z));
    }
    const glm::vec2 centre = pose.positions.empty() ? glm::vec2(0.0f) : 0.5f * (lo + hi);
    const float pixelsPerUnit =
        static_cast<float>(m_height) / (2.0f * std::tan(glm::radians(camera.fovYDeg) * 0.5f));
    m_grid.draw(overlayView(camera).viewProj, camera.eye(), centre, pixelsPerUnit);
}

bool Renderer::draw(const core::Pose& pose, const DrawOptions& options, const OrbitCamera& camera) {
    auto* f = internal::gl();
    if (!f || !m_initialized) return false;
    m_timer.collect(false);
    // Antialiasing in a framebuffer of our own, resolved into the caller's at the end; if
    // the driver refuses it, draw without rather than not at all.
    const bool multisample = m_samples > 1 && m_multisample.ensure(m_width, m_height, m_samples);
    if (multisample) m_multisample.begin();
    f->glViewport(0, 0, m_width, m_height);
    f->glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const bool drawn = drawCharacter(pose, options, camera);
    if (multisample) m_multisample.resolve();
    internal::checkGlError("render::Renderer::draw()");
    return drawn;
}

bool Renderer::drawCharacter(const core::Pose& pose, const DrawOptions& options,
                             const OrbitCamera& camera) {
    if (!hasCharacter()) return true;  // an empty viewport is not an error
    if (pose.jointCount() != m_jointCount) {
        m_error = QStringLiteral("pose has %1 joints, the character %2")
                      .arg(pose.jointCount())
                      .arg(m_jointCount);
        return false;
    }
    if (!m_backend || !m_backendPrepared) {
        m_error = m_backend ? QStringLiteral("backend %1 is not prepared for this character")
                                  .arg(QString::fromStdString(backendName()))
                            : QStringLiteral("no skinning backend selected");
        return false;
    }
    m_error.clear();
    auto* f = internal::gl();
    f->glEnable(GL_DEPTH_TEST);
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_CULL_FACE);  // open meshes and inverted windings must still show
    if (!skinFrame(pose)) return false;
    QElapsedTimer t;
    t.start();
    m_timer.begin();
    bool drawn = createAids(options);
    if (drawn && options.grid) drawGrid(pose, camera);  // first: the mesh covers it
    drawn = drawn && drawMesh(options, camera);
    if (options.skeleton) drawSkeleton(pose, options, camera);
    if (drawn && options.jointAxes)
        m_jointAxes.draw(pose, overlayView(camera), std::max(2.0f, m_height / 350.0f));
    if (drawn && options.axisGizmo) m_gizmo.draw(camera.view(), m_width, m_height);
    m_timer.end();
    m_stats.drawMs = msSince(t);
    m_stats.gpuMs = m_timer.lastMs();
    m_stats.frames = 1;
    return drawn;
}

glm::vec3 Renderer::projectJoint(const core::Pose& pose, int joint,
                                 const OrbitCamera& camera) const {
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
