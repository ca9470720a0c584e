#include "render/overlay_vertex.h"

#include "render/internal/gl.h"

namespace render {

void createOverlayVertexArray(Buffer& buffer, VertexArray& vao, std::size_t count) {
    buffer.create(GL_ARRAY_BUFFER);
    buffer.allocate(nullptr, count * sizeof(OverlayVertex), GL_STREAM_DRAW);
    vao.create();
    vao.bind();
    buffer.bind();
    VertexArray::floatAttribute(0, 3, GL_FLOAT, sizeof(OverlayVertex),
                                offsetof(OverlayVertex, position));
    VertexArray::floatAttribute(1, 4, GL_FLOAT, sizeof(OverlayVertex),
                                offsetof(OverlayVertex, color));
    VertexArray::floatAttribute(2, 1, GL_FLOAT, sizeof(OverlayVertex),
                                offsetof(OverlayVertex, size));
    VertexArray::unbind();
}

}  // namespace render
