#include "render/gpu_backends.h"

#include <QOpenGLContext>

#include "render/internal/gl.h"
#include "render/skinner_program.h"

namespace render {

GpuSkinningBackend::~GpuSkinningBackend() {
    if (contextUsable()) releaseGl();
}

bool GpuSkinningBackend::prepare(const core::Character& character, core::Report& report) {
    QString error;
    if (prepareGl(character, true, &error)) return true;
    report.error(character.name, 0, m_row.info.name + ": " + error.toStdString());
    return false;
}

bool GpuSkinningBackend::prepareForDrawing(const core::Character& character, QString* error) {
    QString why;
    if (prepareGl(character, false, &why)) return true;
    if (error) *error = QString::fromStdString(m_row.info.name) + QStringLiteral(": ") + why;
    return false;
}

bool GpuSkinningBackend::skin(const core::Pose& pose, std::span<glm::vec3> positions,
                              std::span<glm::vec3> normals, core::NormalLength) {
    const size_t n = static_cast<size_t>(m_vertexCount);
    if (!m_readbackReady || positions.size() != n || (!normals.empty() && normals.size() != n))
        return false;
    if (!contextUsable() || !m_deformer.update(pose)) return false;
    if (m_row.stage == GpuStage::Compute) {
        if (!m_deformer.dispatch(m_output, !normals.empty(), GL_BUFFER_UPDATE_BARRIER_BIT))
            return false;
        // Positions then normals, tightly packed: the spans' own layout.
        m_output.read(0, positions.data(), positions.size_bytes());
        if (!normals.empty())
            m_output.read(positions.size_bytes(), normals.data(), normals.size_bytes());
        return true;
    }
    m_program.bind();
    m_deformer.bindBlocks();
    const bool ok = m_readback.capture(m_mesh, positions, normals);
    VertexArray::unbind();
    return ok;
}

bool GpuSkinningBackend::deformInPlace(const core::Pose& pose, bool withNormals,
                                       core::NormalLength) {
    if (!m_readbackReady || !contextUsable() || !m_deformer.update(pose)) return false;
    if (m_row.stage == GpuStage::Compute) {
        if (!m_deformer.dispatch(m_output, withNormals, GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT))
            return false;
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

bool GpuSkinningBackend::prepareGl(const core::Character& character, bool withReadback,
                                   QString* error) {
    if (contextUsable()) releaseGl();
    m_context.clear();
    m_readbackReady = false;
    bool ok = m_deformer.create(m_row, character, error);
    if (ok) {
        m_context = QOpenGLContext::currentContext();
        m_vertexCount = character.mesh.vertexCount();
    }
    if (ok && withReadback) {
        if (m_row.stage == GpuStage::Compute) {
            ok = m_output.create(GL_ARRAY_BUFFER);
            if (ok)
                m_output.allocate(nullptr, static_cast<size_t>(m_vertexCount) * 6 * sizeof(float),
                                  GL_STREAM_READ);
        } else {
            SkinnerVariant variant;
            variant.skinning = m_deformer.shaderDefines();
            variant.feedback = true;
            ok = m_mesh.create(character.mesh, error) &&
                 buildSkinnerProgram(variant, m_program, error) && m_readback.create(m_vertexCount);
        }
        m_readbackReady = ok;
    }
    if (!ok) {
        if (internal::hasCurrentContext()) releaseGl();
        m_context.clear();
    }
    return ok;
}

// GL names are only valid in the context (share group) that created them.
bool GpuSkinningBackend::contextUsable() const {
    QOpenGLContext* current = QOpenGLContext::currentContext();
    return m_context && current && internal::hasCurrentContext() &&
           QOpenGLContext::areSharing(current, m_context.data()) && m_deformer.isCreated();
}

void GpuSkinningBackend::releaseGl() {
    m_readback.release();
    m_program.release();
    m_mesh.release();
    m_output.release();
    m_deformer.release();
    m_vertexCount = 0;
    m_readbackReady = false;
}

void registerGpuBackends(core::BackendRegistry& registry) {
    for (const GpuMethodRow& row : gpuMethodRows())
        registry.add(row.info, [&row] { return std::make_unique<GpuSkinningBackend>(row); });
}

const core::BackendRegistry& allBackends() {
    static const core::BackendRegistry registry = [] {
        core::BackendRegistry r;
        core::registerCpuBackends(r);
        registerGpuBackends(r);
        return r;
    }();
    return registry;
}

}  // namespace render
