#pragma once
// render::Renderer: draws a skinned character for a pose into the bound framebuffer, and
// owns every GL resource that takes (conventions item 8). It is what the viewport widget
// (ui/) and the offscreen renderer drive:
//
//   initializeGL():  renderer.initialize(&error); renderer.setCharacter(character, &error);
//                    connect(context(), &QOpenGLContext::aboutToBeDestroyed, ...cleanup...)
//   resizeGL(w, h):  renderer.resize(w * dpr, h * dpr);
//   paintGL():       renderer.draw(pose, drawOptions, camera);
//   cleanup():       makeCurrent(); renderer.cleanup(); doneCurrent();  (also from ~Widget)
//
// Constructing and destroying a Renderer needs no context; every other method except the
// pure helpers (project...) requires the context it was initialised in to be current.
// The renderer takes backend objects (created from a core::BackendRegistry, in practice
// render::allBackends()) and never looks at their names: CPU backends skin on the CPU and
// stream the result; GPU backends (render::GpuSkinningBackend) deform in the vertex shader
// from the same static buffer, or fill the stream buffer with a compute shader, through
// their GpuDeformer (render/gpu_deformer.h). No GPU backend reads anything back to draw.

#include <QImage>
#include <QMetaObject>
#include <QString>
#include <glm/vec2.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/character.h"
#include "core/pose.h"
#include "core/skinning_backend.h"
#include "render/axis_gizmo.h"
#include "render/camera.h"
#include "render/ghost_wireframe.h"
#include "render/gpu_backends.h"
#include "render/gpu_timer.h"
#include "render/grid_overlay.h"
#include "render/joint_axes_overlay.h"
#include "render/mesh_buffers.h"
#include "render/multisample_target.h"
#include "render/overlay_view.h"
#include "render/render_options.h"
#include "render/skeleton_overlay.h"
#include "render/skinner_program.h"
#include "render/texture.h"

class QOpenGLContext;
class QSurface;

namespace render {

class Renderer {
public:
    Renderer();
    ~Renderer();  // calls cleanup() when a context is current
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Creates the texture (checker until setTexture()), timer and base programs. False with
    // *error when the context is missing or below 3.3, or a shader does not build.
    bool initialize(QString* error);
    // Releases every GL resource; the renderer is back to its constructed state.
    void cleanup();
    // Calls cleanup() when `context` is about to be destroyed, making it current on
    // `surface` first (the signal may come while another context is current). For owners
    // without their own cleanup slot (QOpenGLWindow, offscreen); replaces an earlier
    // connection, and the destructor disconnects.
    void cleanupOnDestroy(QOpenGLContext* context, QSurface* surface);
    bool isInitialized() const { return m_initialized; }

    // Uploads `character` and prepares the current backend for it. The renderer copies what
    // it needs; `character` need not outlive it.
    bool setCharacter(const core::Character& character, QString* error);
    void clearCharacter();
    bool hasCharacter() const { return m_mesh.isCreated(); }
    // Takes `backend` (a new, unprepared one) and prepares it for `character` (the one given
    // to setCharacter()); setCharacter() prepares it again for a new character. False with
    // *error when it is null or cannot deform the character here (its method's
    // precondition, or for a GPU backend checkGpuMethod(): influences, OpenGL 4.3 for
    // compute); the previous backend then stays selected.
    bool setBackend(std::unique_ptr<core::SkinningBackend> backend,
                    const core::Character& character, QString* error);
    // The same with a new backend of that name from render::allBackends(); false with
    // *error for an unknown name.
    bool setBackend(const std::string& name, const core::Character& character, QString* error);
    // The selected backend's name ("" before the first setBackend()).
    std::string backendName() const { return m_backend ? m_backend->info().name : std::string(); }
    bool backendIsGpu() const { return m_gpuBackend != nullptr; }

    // Antialiasing: 0 draws straight into the bound framebuffer; N > 1 draws into an
    // N-sample framebuffer of the target's size owned by the renderer and resolves it into
    // the bound one at the end of draw() (N is clamped to GL_MAX_SAMPLES). Takes effect at
    // the next draw; the storage is made once per size / sample count.
    void setSamples(int samples) { m_samples = samples > 1 ? samples : 0; }
    int samples() const { return m_samples; }

    // The colour texture (null image: the generated checker). False without a context.
    bool setTexture(const QImage& image);
    // Rebuilds all programs from the shader files (hot reload); on failure the old
    // programs stay in use and *error says why.
    bool reloadShaders(QString* error);

    // Size of the target in device pixels (glViewport and aspect).
    void resize(int width, int height);
    int width() const { return m_width; }
    int height() const { return m_height; }

    // The ground grid's spacing for the current character (gridSpacing() of its bind-pose
    // size; the 1 m default without one).
    const GridSpacing& gridSpacing() const { return m_gridSpacing; }

    // Clears and draws the character in `pose` (its joint count); with no character only
    // the background (true). In order: the grid (options.grid), the mesh, the skeleton, the
    // joint axes, the axis gizmo (each created at the first frame that asks for it). False when the
    // pose does not fit or a shader failed, with errorString() saying why (cleared by the next
    // successful draw). options.scalars and options.ghostPositions are read during the call only
    // (uploaded when their version says they changed); a mis-sized one is drawn as absent, not an
    // error.
    bool draw(const core::Pose& pose, const DrawOptions& options, const OrbitCamera& camera);
    const FrameStats& lastFrameStats() const { return m_stats; }
    // Waits for this frame's GPU timer result (offscreen use; the viewport need not).
    double waitGpuTime() { return m_stats.gpuMs = m_timer.collect(true); }
    QString errorString() const { return m_error; }

    // Picking helpers (pure, no GL): joint `joint` of `pose` in pixels (x right, y down,
    // z depth), and the joint nearest to `pixel` within `radiusPx` (-1 when none; the
    // front-most wins among those within the radius).
    glm::vec3 projectJoint(const core::Pose& pose, int joint, const OrbitCamera& camera) const;
    int pickJoint(const core::Pose& pose, const OrbitCamera& camera, const glm::vec2& pixel,
                  float radiusPx) const;

private:
    ShaderProgram* program(const SkinnerVariant& variant);
    bool skinFrame(const core::Pose& pose);
    bool drawMesh(const DrawOptions& options, const OrbitCamera& camera);
    bool uploadOverlays(const DrawOptions& options, bool& hasScalars, bool& hasGhost);
    void setScalarUniforms(const ShaderProgram& p, const DrawOptions& o, bool hasScalars) const;
    void drawSkeleton(const core::Pose& pose, const DrawOptions& options,
                      const OrbitCamera& camera);
    bool createAids(const DrawOptions& options);
    void drawGrid(const core::Pose& pose, const OrbitCamera& camera);
    OverlayView overlayView(const OrbitCamera& camera) const;
    bool drawCharacter(const core::Pose& pose, const DrawOptions& options,
                       const OrbitCamera& camera);
    void setFrameUniforms(const ShaderProgram& p, const DrawOptions& o, const OrbitCamera& c) const;

    bool m_initialized = false;
    QMetaObject::Connection m_destroyConnection;
    QString m_error;
    int m_width = 1, m_height = 1;

    bool prepareBackend(core::SkinningBackend& backend, const core::Character& character,
                        QString* error);

    std::unique_ptr<core::SkinningBackend> m_backend;
    GpuSkinningBackend* m_gpuBackend = nullptr;  // m_backend when it is a GPU one
    bool m_backendPrepared = false;              // for the current character
    std::vector<glm::vec3> m_positions;          // CPU backend output, vertexCount
    std::vector<glm::vec3> m_normals;
    int m_jointCount = 0;
    std::vector<glm::vec3> m_jointColors;  // dominant-joint colours (color_ramps.h's table)
    std::vector<int> m_parents;            // the character's, for the joint axes
    GridSpacing m_gridSpacing;
    float m_characterSize = 1.0f;  // largest bind-pose extent, metres
    int m_samples = 0;

    MeshBuffers m_mesh;
    MultisampleTarget m_multisample;
    Texture m_texture;
    SkeletonOverlay m_skeleton;
    GhostWireframe m_ghost;  // created at the first frame that has ghost positions
    GridOverlay m_grid;      // these three at the first frame that asks for them
    JointAxesOverlay m_jointAxes;
    AxisGizmo m_gizmo;
    GpuTimer m_timer;
    struct CachedProgram {
        SkinnerVariant variant;
        ShaderProgram program;
    };
    std::vector<CachedProgram> m_programs;
    FrameStats m_stats;
};

}  // namespace render
