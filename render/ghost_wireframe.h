#pragma once
// render::GhostWireframe: the mesh's polygon edges at positions of a second deformation
// (DrawOptions::ghostPositions: another skinning method's result, say), drawn as 1-pixel
// lines in one translucent colour over the shaded mesh. Owns a position buffer, a vertex
// array that draws it with the mesh's own edge index buffer (MeshBuffers::edgeBuffer()),
// and the program (shaders/ghost.vert/.frag). Move-only; empty state without a context.

#include <QString>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "render/gl_buffer.h"
#include "render/internal/upload_stamp.h"
#include "render/shader_program.h"
#include "render/vertex_array.h"

namespace render {

class MeshBuffers;

class GhostWireframe {
public:
    // Builds the program and the vertex array for `mesh` (created; context current): a
    // position buffer of mesh.vertexCount() entries and mesh's edge index buffer, which is
    // referenced, not copied, so release() this before or with `mesh`. False with *error
    // when a shader does not build or the mesh is not created.
    bool create(const MeshBuffers& mesh, QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    // Uploads `positions` unless `version` is non-zero and it, positions.data() and the
    // size equal the last upload's (internal::UploadStamp). True when the buffer holds `positions`;
    // false, uploading nothing, when positions.size() is not the mesh's vertex count (empty
    // included).
    bool setPositions(std::span<const glm::vec3> positions, std::uint64_t version);

    // Draws the edges at the uploaded positions in `color`, alpha-blended (the colour only:
    // destination alpha is kept), depth-tested
    // (GL_LEQUAL) without writing depth, so the ghost never hides itself or what is drawn
    // after it. Edges lying on the mesh need its faces pushed back by glPolygonOffset
    // (render::Renderer does). Leaves blending off and no vertex array bound.
    void draw(const glm::mat4& viewProj, const glm::vec4& color) const;

private:
    ShaderProgram m_program;
    VertexArray m_vao;
    Buffer m_positions;
    internal::UploadStamp m_stamp;
    int m_vertexCount = 0;
    int m_edgeIndices = 0;
};

}  // namespace render
