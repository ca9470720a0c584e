#include "render/compute_skinner.h"

#include <algorithm>
#include <vector>

#include "render/internal/gl.h"
#include "render/joint_block.h"
#include "render/mesh_buffers.h"
#include "render/skinner_program.h"

namespace render {
namespace {

// The std430 BindVertex of shaders/skinner.comp (64 bytes).
struct BindVertex {
    float position[4];
    float normal[4];
    std::uint32_t joints[4];
    float weights[4];
};
static_assert(sizeof(BindVertex) == 64);

constexpr GLuint kInputBinding = 0;   // layout(binding) of BindVertices
constexpr GLuint kOutputBinding = 1;  // layout(binding) of Deformed

BindVertex packVertex(const core::SkinnedMesh& mesh, int v) {
    BindVertex b{};
    const glm::vec3 p = mesh.positions()[static_cast<size_t>(v)];
    const glm::vec3 n = mesh.normals()[static_cast<size_t>(v)];
    for (int c = 0; c < 3; ++c) {
        b.position[c] = p[c];
        b.normal[c] = n[c];
    }
    std::vector<core::Influence> inputs(mesh.influences(v).begin(), mesh.influences(v).end());
    if (static_cast<int>(inputs.size()) > kGpuInfluences)  // as MeshBuffers: the largest weights
        std::stable_sort(
            inputs.begin(), inputs.end(),
            [](const core::Influence& a, const core::Influence& c) { return a.weight > c.weight; });
    for (size_t k = 0; k < std::min<size_t>(inputs.size(), kGpuInfluences); ++k) {
        b.joints[k] = inputs[k].joint;
        b.weights[k] = inputs[k].weight;
    }
    return b;
}

}  // namespace

bool ComputeSkinner::create(const core::SkinnedMesh& mesh, const QStringList& methodDefines,
                            QString* error) {
    release();
    if (!internal::gl43()) {
        if (error)
            *error = QStringLiteral("needs OpenGL 4.3 compute shaders; this context is %1")
                         .arg(internal::currentVersionText());
        return false;
    }
    ProgramDesc desc;
    desc.compute.emplace();
    if (!loadSkinningShader(QStringLiteral("skinner.comp"), *desc.compute, error)) return false;
    desc.version = 430;
    desc.defines = methodDefines;
    desc.defines << QStringLiteral("LOCAL_SIZE %1").arg(kLocalSize);
    if (!m_program.build(desc, error)) return false;
    m_program.bind();
    m_program.bindUniformBlock("Joints", kJointBlockBinding);
    m_vertexCountLocation = m_program.uniformLocation("u_vertexCount");
    m_withNormalsLocation = m_program.uniformLocation("u_withNormals");
    m_vertexCount = mesh.vertexCount();
    std::vector<BindVertex> vertices(static_cast<size_t>(m_vertexCount));
    for (int v = 0; v < m_vertexCount; ++v) vertices[static_cast<size_t>(v)] = packVertex(mesh, v);
    m_input.create(GL_SHADER_STORAGE_BUFFER);
    m_input.allocate(vertices.data(), vertices.size() * sizeof(BindVertex), GL_STATIC_DRAW);
    internal::checkGlError("render::ComputeSkinner::create()");
    return true;
}

void ComputeSkinner::release() {
    m_input.release();
    m_program.release();
    m_vertexCount = 0;
    m_vertexCountLocation = m_withNormalsLocation = -1;
}

bool ComputeSkinner::dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const {
    auto* f = internal::gl43();
    if (!f || !isCreated() ||
        output.size() < static_cast<size_t>(m_vertexCount) * 6 * sizeof(float))
        return false;
    m_program.bind();
    f->glUniform1ui(m_vertexCountLocation, static_cast<GLuint>(m_vertexCount));
    f->glUniform1i(m_withNormalsLocation, withNormals ? 1 : 0);
    f->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInputBinding, m_input.id());
    f->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kOutputBinding, output.id());
    const auto groups = static_cast<GLuint>((m_vertexCount + kLocalSize - 1) / kLocalSize);
    f->glDispatchCompute(groups, 1, 1);
    // The writes are incoherent until a barrier orders them before their consumer.
    f->glMemoryBarrier(barriers);
    f->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kOutputBinding, 0);
    internal::checkGlError("render::ComputeSkinner::dispatch()");
    return true;
}

}  // namespace render
