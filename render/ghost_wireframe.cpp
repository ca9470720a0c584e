#include "render/ghost_wireframe.h"

#include "render/internal/gl.h"
#include "render/mesh_buffers.h"

namespace render {

bool GhostWireframe::create(const MeshBuffers& mesh, QString* error) {
    if (!mesh.isCreated()) {
        if (error) *error = QStringLiteral("render::GhostWireframe: the mesh is not uploaded");
        return false;
    }
    ProgramDesc desc;
    if (!loadShaderFile(QStringLiteral("ghost.vert"), desc.vertex, error) ||
        !loadShaderFile(QStringLiteral("ghost.frag"), desc.fragment, error) ||
        !m_program.build(desc, error))
        return false;
    m_vertexCount = mesh.vertexCount();
    m_edgeIndices = mesh.edgeIndexCount();
    m_positions.create(GL_ARRAY_BUFFER);
    m_positions.allocate(nullptr, static_cast<size_t>(m_vertexCount) * sizeof(glm::vec3),
                         GL_DYNAMIC_DRAW);
    m_stamp.reset();
    m_vao.create();
    m_vao.bind();
    m_positions.bind();
    VertexArray::floatAttribute(0, 3, GL_FLOAT, 0, 0);
    mesh.edgeBuffer().bind();  // element buffer binding is vertex array state
    VertexArray::unbind();
    internal::checkGlError("render::GhostWireframe::create()");
    return true;
}

void GhostWireframe::release() {
    m_vao.release();
    m_positions.release();
    m_program.release();
    m_stamp.reset();
    m_vertexCount = m_edgeIndices = 0;
}

bool GhostWireframe::setPositions(std::span<const glm::vec3> positions, std::uint64_t version) {
    if (!isCreated() || positions.size() != static_cast<size_t>(m_vertexCount)) return false;
    if (!m_stamp.changed(version, positions.data(), positions.size())) return true;
    m_positions.orphan();
    m_positions.write(0, positions.data(), positions.size_bytes());
    return true;
}

void GhostWireframe::draw(const glm::mat4& viewProj, const glm::vec4& color) const {
    auto* f = internal::gl();
    if (!f || !isCreated()) return;
    m_program.bind();
    m_program.setUniform("u_viewProj", viewProj);
    m_program.setUniform("u_color", color);
    f->glEnable(GL_BLEND);
    // Colour blends; destination alpha stays as cleared (opaque). Blending alpha too would
    // leave it below 1 under the lines, and a premultiplied read-back (offscreen renders'
    // QOpenGLFramebufferObject::toImage()) would then brighten them.
    f->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    f->glDepthFunc(GL_LEQUAL);
    f->glDepthMask(GL_FALSE);
    m_vao.bind();
    f->glDrawElements(GL_LINES, m_edgeIndices, GL_UNSIGNED_INT, nullptr);
    VertexArray::unbind();
    f->glDepthMask(GL_TRUE);
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_BLEND);
    internal::checkGlError("render::GhostWireframe::draw()");
}

}  // namespace render
