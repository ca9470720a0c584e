#pragma once
// render::FeedbackReadback: captures the skinner's per-vertex outputs with transform
// feedback and copies them to CPU memory, so GPU-deformed vertices can be compared with the
// CPU ones (and exported, picked). The vertex shader runs on GL_POINTS, one per vertex,
// with rasterisation off; the program must have been linked with the varyings
// "tf_position" and "tf_normal" (interleaved, 6 floats a vertex). Move-only; empty state
// without a context.

#include <glm/vec3.hpp>
#include <span>

#include "render/gl_buffer.h"

namespace render {

class MeshBuffers;

class FeedbackReadback {
public:
    bool create(int vertexCount);  // false without a current context
    void release();
    bool isCreated() const { return m_buffer.isCreated(); }

    // Runs the bound program over `mesh` and reads back (waits for the GPU).
    // positions: vertexCount entries; normals: vertexCount entries or empty.
    bool capture(const MeshBuffers& mesh, std::span<glm::vec3> positions,
                 std::span<glm::vec3> normals);
    // Runs the bound program over `mesh` into the feedback buffer and waits for the GPU
    // (glFinish), without reading back: the device-side cost alone.
    bool run(const MeshBuffers& mesh);

private:
    void runPass(const MeshBuffers& mesh);  // the capture draw; buffer left bound

    Buffer m_buffer;
    int m_vertexCount = 0;
};

}  // namespace render
