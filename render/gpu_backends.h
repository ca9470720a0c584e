#pragma once
// The GPU skinning backends (one per row of render/gpu_methods.h), registered in the same
// core::BackendRegistry as the CPU ones. render::allBackends() is that one registry: what
// the application, the command line and the tests create every backend from.
//
// As core::SkinningBackend (export, picking, tests, benchmarks) these backends need a
// CURRENT OpenGL context (3.3; 4.3 for compute rows), on the thread that calls them:
// prepare() creates their GL objects in it and fails with a clear message without one (or
// when the method cannot deform the character: checkGpuMethod()); skin() deforms and reads
// the result back (waiting for the GPU: transform feedback for the vertex-shader rows, the
// output buffer for compute rows); deformInPlace() runs the skinning pass only and waits
// with glFinish (what benchmarks time). Both return false when no context, or one not
// sharing with prepare()'s, is current. Destroy them with that context current.
// render::Renderer draws them from its own buffers, through prepareForDrawing() and
// deformer() (no read-back).

#include <QPointer>
#include <QString>
#include <memory>

#include "core/skinning_backend.h"
#include "render/feedback_readback.h"
#include "render/gpu_deformer.h"
#include "render/gpu_methods.h"
#include "render/mesh_buffers.h"
#include "render/shader_program.h"

class QOpenGLContext;

namespace render {

class GpuSkinningBackend final : public core::SkinningBackend {
public:
    explicit GpuSkinningBackend(const GpuMethodRow& row) : m_row(row) {}
    ~GpuSkinningBackend() override;

    const core::BackendInfo& info() const override { return m_row.info; }
    const GpuMethodRow& row() const { return m_row; }
    std::string simdTarget() const override { return ""; }

    bool prepare(const core::Character& character, core::Report& report) override;
    using core::SkinningBackend::deformInPlace;
    using core::SkinningBackend::skin;
    // GPU normals come out of the shader unit length whatever `length` asks.
    bool skin(const core::Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals,
              core::NormalLength length) override;
    bool deformInPlace(const core::Pose& pose, bool withNormals,
                       core::NormalLength length) override;

    // Prepares only the deformer (no read-back objects): what a renderer that draws this
    // backend from its own mesh buffers needs. False with *error as prepare().
    bool prepareForDrawing(const core::Character& character, QString* error);
    const GpuDeformer& deformer() const { return m_deformer; }
    GpuDeformer& deformer() { return m_deformer; }

private:
    bool prepareGl(const core::Character& character, bool withReadback, QString* error);
    bool contextUsable() const;
    void releaseGl();

    const GpuMethodRow& m_row;
    QPointer<QOpenGLContext> m_context;
    GpuDeformer m_deformer;
    int m_vertexCount = 0;
    bool m_readbackReady = false;
    // Vertex-shader rows: the mesh, the skinner's feedback variant and the capture buffer.
    MeshBuffers m_mesh;
    ShaderProgram m_program;
    FeedbackReadback m_readback;
    // Compute rows: the output buffer (positions, then normals).
    Buffer m_output;
};

// Adds one backend per row of gpuMethodRows() to `registry`, in that order.
void registerGpuBackends(core::BackendRegistry& registry);

// The application's one registry: the core's CPU backends, then the GPU ones. Built once.
const core::BackendRegistry& allBackends();

}  // namespace render
