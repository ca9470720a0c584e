#pragma once
// render::AxisGizmo: the world axes in the bottom-left corner of the view, turning with the
// camera (X red, Y green, Z blue, each a line from the centre to a coloured disc with its
// letter in it, drawn back to front), as 3D tools show them. Drawn last, over everything,
// in a square viewport of its own. Owns its buffer, vertex array and the programs
// (lines.vert/.geom/.frag and the POINTS variant). Move-only; empty state without a context.

#include <QString>
#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "render/gl_buffer.h"
#include "render/overlay_vertex.h"
#include "render/shader_program.h"
#include "render/vertex_array.h"

namespace render {

// World X, Y and Z as the camera with view matrix `view` sees them (its rotation only):
// x right, y up on the screen, z towards the viewer. Unit length.
std::array<glm::vec3, 3> gizmoAxisDirections(const glm::mat4& view);

// The gizmo's square in a `width` x `height` pixel target: its lower-left corner in GL
// pixels (origin bottom-left) and its side, 12 % of the height between 64 and 120 px (and
// never more than the target), a twelfth of the side from the corner.
struct GizmoRect {
    int x = 0, y = 0, side = 0;
};
GizmoRect axisGizmoRect(int width, int height);

class AxisGizmo {
public:
    bool create(QString* error);  // false with *error when a shader does not build
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    // Draws the gizmo for `view` into axisGizmoRect(width, height) of the bound target,
    // over what is there (the depth test disabled, and left so); restores the viewport to
    // the whole target and leaves blending off.
    void draw(const glm::mat4& view, int width, int height);

private:
    using Vertex = OverlayVertex;
    struct AxisRange {
        int line = 0, letter = 0, letterCount = 0, tip = 0;
    };
    void fill(const glm::mat4& view, float side);

    std::vector<Vertex> m_vertices;
    std::array<AxisRange, 3> m_ranges{};  // back to front
    Buffer m_buffer;
    VertexArray m_vao;
    ShaderProgram m_lines;
    ShaderProgram m_points;
};

}  // namespace render
