#include "render/joint_axes_overlay.h"

#include <cstddef>

#include "render/internal/gl.h"
#include "render/skeleton_shapes.h"

namespace render {
namespace {

// X red, Y green, Z blue, bright enough to read over the mesh and the bones.
constexpr float kAxisColors[3][4] = {
    {0.96f, 0.26f, 0.26f, 1.0f}, {0.35f, 0.88f, 0.30f, 1.0f}, {0.28f, 0.52f, 1.0f, 1.0f}};

}  // namespace

bool JointAxesOverlay::create(std::span<const int> parents, float fallbackLength, float maxLength,
                              QString* error) {
    ProgramDesc desc;
    ShaderSource geometry;
    if (!loadShaderFile("lines.vert", desc.vertex, error) ||
        !loadShaderFile("lines.geom", geometry, error) ||
        !loadShaderFile("lines.frag", desc.fragment, error))
        return false;
    desc.geometry = geometry;
    if (!m_lines.build(desc, error)) return false;
    m_parents.assign(parents.begin(), parents.end());
    m_fallback = fallbackLength;
    m_maxLength = maxLength;
    m_vertices.assign(m_parents.size() * 6, Vertex{});
    createOverlayVertexArray(m_buffer, m_vao, m_vertices.size());
    return true;
}

void JointAxesOverlay::release() {
    m_vao.release();
    m_buffer.release();
    m_lines.release();
    m_parents.clear();
    m_vertices.clear();
}

void JointAxesOverlay::fill(const core::Pose& pose) {
    const std::vector<float> lengths =
        jointAxisLengths(pose.positions, m_parents, m_fallback, m_maxLength);
    size_t i = 0;
    for (size_t j = 0; j < m_parents.size(); ++j) {
        const glm::vec3 p = pose.positions[j];
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 unit(0.0f);
            unit[axis] = 1.0f;
            const glm::vec3 q = p + pose.orientations[j] * unit * lengths[j];
            const float* c = kAxisColors[axis];
            m_vertices[i++] = {{p.x, p.y, p.z}, {c[0], c[1], c[2], c[3]}, 0.0f};
            m_vertices[i++] = {{q.x, q.y, q.z}, {c[0], c[1], c[2], c[3]}, 0.0f};
        }
    }
    m_buffer.orphan();
    m_buffer.write(0, m_vertices.data(), i * sizeof(Vertex));
}

void JointAxesOverlay::draw(const core::Pose& pose, const OverlayView& view, float widthPx) {
    auto* f = internal::gl();
    if (!f || !isCreated() || pose.jointCount() != static_cast<int>(m_parents.size())) return;
    fill(pose);
    m_vao.bind();
    f->glEnable(GL_BLEND);
    // Colour blends, destination alpha stays opaque (see GhostWireframe::draw()).
    f->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    f->glDepthMask(GL_FALSE);
    m_lines.bind();
    m_lines.setUniform("u_viewProj", view.viewProj);
    m_lines.setUniform("u_viewport", view.viewport);
    m_lines.setUniform("u_width", widthPx);
    // Pass 0: faint, through the mesh. Pass 1: opaque where not hidden.
    for (int pass = 0; pass < 2; ++pass) {
        f->glDepthFunc(pass == 0 ? GL_ALWAYS : GL_LEQUAL);
        m_lines.setUniform("u_alpha", pass == 0 ? 0.55f : 1.0f);
        f->glDrawArrays(GL_LINES, 0, static_cast<int>(m_vertices.size()));
    }
    f->glDepthMask(GL_TRUE);
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_BLEND);
    VertexArray::unbind();
    internal::checkGlError("render::JointAxesOverlay::draw()");
}

}  // namespace render
