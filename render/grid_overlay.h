#pragma once
// render::GridOverlay: a ground grid on the plane y = 0 (the camera's up axis is +Y,
// render/camera.h), drawn before the mesh so the mesh hides it. Metric spacing chosen from
// the character's size (gridSpacing()), major lines brighter than the minor ones, the lines
// through the world origin tinted as the X (red) and Z (blue) axes, everything fading out
// towards the edge of a disc centred under the character. One static line buffer built when
// the spacing changes, one draw call per frame (the position follows the character through
// uniforms only). Owns the buffer, vertex array and program (shaders/grid.vert/.frag).
// Move-only; empty state without a context.

#include <QString>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/gl_buffer.h"
#include "render/shader_program.h"
#include "render/vertex_array.h"

namespace render {

// Metres between grid lines and how far the grid reaches.
struct GridSpacing {
    float major = 1.0f;       // the brighter lines: the power of ten at or below the size
    float minor = 0.1f;       // a tenth of major
    float halfExtent = 4.0f;  // the grid fades out at this distance from its centre
    friend bool operator==(const GridSpacing&, const GridSpacing&) = default;
};

// The spacing for a character `size` metres across (its largest bind-pose extent): major
// = 10^floor(log10(size)) (1 m for anything from 1 to 10 m: a human gets 1 m lines with
// 10 cm subdivisions, a 20 cm model 10 cm / 1 cm), halfExtent = twice the size rounded up
// to whole major cells. A size that is not finite and positive counts as 1 m.
GridSpacing gridSpacing(float size);

class GridOverlay {
public:
    // Builds the program (once) and the line buffer for `spacing` (again only when it
    // differs from the current one). False with *error when a shader does not build.
    bool create(const GridSpacing& spacing, QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }
    const GridSpacing& spacing() const { return m_spacing; }

    // Draws the grid centred under `centre` (xz, world; the lines stay at whole multiples
    // of the spacing, only the fade moves with it), blended over what is drawn, depth-tested
    // without writing depth. eye: the camera position; pixelsPerUnit: the viewport height
    // over 2 tan(fovY / 2), so minor lines closer together than a few pixels fade out instead
    // of turning into a moiré. Leaves blending off and no vertex array bound.
    void draw(const glm::mat4& viewProj, const glm::vec3& eye, const glm::vec2& centre,
              float pixelsPerUnit) const;

private:
    struct Vertex {
        float local[2];  // xz relative to the grid origin
        float along;     // 0: the line runs along x (constant z); 1: along z
        float major;     // 1 on major lines
    };
    ShaderProgram m_program;
    Buffer m_buffer;
    VertexArray m_vao;
    GridSpacing m_spacing;
    int m_vertexCount = 0;
};

}  // namespace render
