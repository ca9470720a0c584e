#pragma once
// render::OverlayVertex: the vertex of shaders/lines.vert (and its POINTS and bones
// variants), which the skeleton, joint-axes and axis-gizmo overlays all stream each frame,
// and the one place that lays it out in a vertex array.

#include <cstddef>

#include "render/gl_buffer.h"
#include "render/vertex_array.h"

namespace render {

struct OverlayVertex {
    float position[3];  // world (gizmo: its own view space)
    float color[4];     // straight alpha
    float size;         // POINTS: diameter in pixels; unused by lines and bones
};

// Creates `buffer` as a GL_STREAM_DRAW array of `count` OverlayVertex and `vao` reading it
// at locations 0 (position), 1 (color) and 2 (size). Needs a current context; leaves no
// vertex array bound.
void createOverlayVertexArray(Buffer& buffer, VertexArray& vao, std::size_t count);

}  // namespace render
