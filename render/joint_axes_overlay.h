#pragma once
// render::JointAxesOverlay: each joint's local frame as three lines from the joint along the
// pose's world orientation applied to unit X (red), Y (green) and Z (blue), as long as
// jointAxisLengths() says (half the joint's shortest bone, capped), visible through the mesh the
// way the skeleton is (faint with the depth test off, then opaque where not hidden). Owns
// its buffer, vertex array and program (lines.vert/.geom/.frag). Move-only; empty state
// without a context.

#include <QString>
#include <span>
#include <vector>

#include "core/pose.h"
#include "render/gl_buffer.h"
#include "render/overlay_vertex.h"
#include "render/overlay_view.h"
#include "render/shader_program.h"
#include "render/vertex_array.h"

namespace render {

class JointAxesOverlay {
public:
    // Compiles the program and sizes the buffer for `parents.size()` joints; a joint without
    // bones gets axes `fallbackLength` long, none gets longer than maxLength (metres). False
    // with *error when a shader does not build.
    bool create(std::span<const int> parents, float fallbackLength, float maxLength,
                QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    // Draws the axes of every joint of `pose` (parents.size() joints; another count draws
    // nothing), lines `widthPx` wide. Leaves blending off, the depth test GL_LESS.
    void draw(const core::Pose& pose, const OverlayView& view, float widthPx);

private:
    using Vertex = OverlayVertex;
    void fill(const core::Pose& pose);

    std::vector<int> m_parents;
    float m_fallback = 0.1f;
    float m_maxLength = 1.0f;
    std::vector<Vertex> m_vertices;  // 6 per joint: X, Y, Z
    Buffer m_buffer;
    VertexArray m_vao;
    ShaderProgram m_lines;
};

}  // namespace render
