#include "render/gpu_backends.h"

#include <QOpenGLContext>
#include <QPointer>
#include <cstring>

#include "render/feedback_readback.h"
#include "render/gpu_deformer.h"
#include "render/internal/gl.h"
#include "render/mesh_buffers.h"
#include "render/skinner_program.h"

namespace render {
namespace {

const core::BackendInfo kGpuLbsSeedInfo{
    kGpuLbsSeed, "GPU linear blend (seed shader)", core::SkinningMethod::LinearBlend,
    core::SkinningDevice::Gpu,
    "The lab's vertex shader shaders/skinner.vert: y = sum w_k (p_jk + q_jk x_k) and normals "
    "on the GPU; read back by transform feedback (needs an OpenGL 3.3 context)."};

const core::BackendInfo kGpuLbsPaletteInfo{
    kGpuLbsPalette, "GPU linear blend (matrix palette)", core::SkinningMethod::LinearBlend,
    core::SkinningDevice::Gpu,
    "Vertex shader blending per-joint matrices pose * inverse(bind) from a uniform block, "
    "applied to bind positions and normals; needs a bind residual ~0 and OpenGL 3.3."};

const core::BackendInfo kGpuLbsComputeInfo{
    kGpuLbsCompute, "GPU linear blend (compute shader)", core::SkinningMethod::LinearBlend,
    core::SkinningDevice::Gpu,
    "Compute shader shaders/skinner.comp: the matrix palette applied per vertex into a buffer "
    "the draw reads directly; needs OpenGL 4.3 and a bind residual ~0."};

const core::BackendInfo& infoOf(GpuMethod method) {
    switch (method) {
        case GpuMethod::Seed: return kGpuLbsSeedInfo;
        case GpuMethod::Palette: return kGpuLbsPaletteInfo;
        case GpuMethod::Compute: return kGpuLbsComputeInfo;
    }
    return kGpuLbsSeedInfo;
}

// One class for the three methods: GpuDeformer does the method's work; this adds the
// read-back (transform feedback of the skinner's feedback variant, or the compute output).
class GpuBackend final : public core::SkinningBackend {
public:
    explicit GpuBackend(GpuMethod method) : m_method(method) {}
    ~GpuBackend() override {
        if (contextUsable()) releaseGl();
    }

    const core::BackendInfo& info() const override { return infoOf(m_method); }
    std::string simdTarget() const override { return ""; }

    bool prepare(const core::Character& character, core::Report& report) override {
        if (contextUsable()) releaseGl();
        QString error;
        if (!prepareGl(character, &error)) {
            report.error(character.name, 0, infoOf(m_method).name + ": " + error.toStdString());
            if (internal::hasCurrentContext()) releaseGl();
            m_context.clear();
            return false;
        }
        return true;
    }

    bool skin(const core::Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals) override {
        const size_t n = static_cast<size_t>(m_vertexCount);
        if (positions.size() != n || (!normals.empty() && normals.size() != n)) return false;
        if (!contextUsable() || !m_deformer.update(pose)) return false;
        if (m_method == GpuMethod::Compute) {
            if (!m_deformer.dispatch(m_output, !normals.empty(), GL_BUFFER_UPDATE_BARRIER_BIT)) return false;
            // Positions then normals, tightly packed: the spans' own layout.
            m_output.read(0, positions.data(), positions.size_bytes());
            if (!normals.empty()) m_output.read(positions.size_bytes(), normals.data(), normals.size_bytes());
            return true;
        }
        m_program.bind();
        m_deformer.bindBlocks();
        const bool ok = m_readback.capture(m_mesh, positions, normals);
        VertexArray::unbind();
        return ok;
    }

    bool deformInPlace(const core::Pose& pose, bool withNormals) override {
        if (!contextUsable() || !m_deformer.update(pose)) return false;
        if (m_method == GpuMethod::Compute) {
            if (!m_deformer.dispatch(m_output, withNormals, GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT)) return false;
            internal::gl()->glFinish();
            return true;
        }
        // The vertex shader always deforms both: withNormals cannot save work there.
        m_program.bind();
        m_deformer.bindBlocks();
        const bool ok = m_readback.run(m_mesh);
        VertexArray::unbind();
        return ok;
    }

private:
    bool prepareGl(const core::Character& character, QString* error) {
        if (!m_deformer.create(m_method, character, error)) return false;
        m_context = QOpenGLContext::currentContext();
        m_vertexCount = character.mesh.vertexCount();
        if (m_method == GpuMethod::Compute) {
            if (!m_output.create(GL_ARRAY_BUFFER)) return false;
            m_output.allocate(nullptr, static_cast<size_t>(m_vertexCount) * 6 * sizeof(float), GL_STREAM_READ);
            return true;
        }
        if (!m_mesh.create(character.mesh, error)) return false;
        SkinnerVariant variant;
        variant.skinning = m_deformer.skinnerSkinning();
        variant.feedback = true;
        variant.maxJoints = m_deformer.maxJoints();
        if (!buildSkinnerProgram(variant, m_program, error)) return false;
        return m_readback.create(m_vertexCount);
    }

    // GL names are only valid in the context (share group) that created them.
    bool contextUsable() const {
        QOpenGLContext* current = QOpenGLContext::currentContext();
        return m_context && current && internal::hasCurrentContext() &&
               QOpenGLContext::areSharing(current, m_context.data()) && m_deformer.isCreated();
    }

    void releaseGl() {
        m_readback.release();
        m_program.release();
        m_mesh.release();
        m_output.release();
        m_deformer.release();
        m_vertexCount = 0;
    }

    GpuMethod m_method;
    QPointer<QOpenGLContext> m_context;
    GpuDeformer m_deformer;
    int m_vertexCount = 0;
    // Seed / Palette: the mesh, the skinner's feedback variant and the capture buffer.
    MeshBuffers m_mesh;
    ShaderProgram m_program;
    FeedbackReadback m_readback;
    // Compute: the output buffer (positions, then normals).
    Buffer m_output;
};

}  // namespace

std::unique_ptr<core::SkinningBackend> makeGpuLbsSeedBackend() { return std::make_unique<GpuBackend>(GpuMethod::Seed); }
std::unique_ptr<core::SkinningBackend> makeGpuLbsPaletteBackend() {
    return std::make_unique<GpuBackend>(GpuMethod::Palette);
}
std::unique_ptr<core::SkinningBackend> makeGpuLbsComputeBackend() {
    return std::make_unique<GpuBackend>(GpuMethod::Compute);
}

void registerGpuBackends(core::BackendRegistry& registry) {
    registry.add(kGpuLbsSeedInfo, makeGpuLbsSeedBackend);
    registry.add(kGpuLbsPaletteInfo, makeGpuLbsPaletteBackend);
    registry.add(kGpuLbsComputeInfo, makeGpuLbsComputeBackend);
}

core::BackendRegistry allBackends() {
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    registerGpuBackends(registry);
    return registry;
}

}  // namespace render
