#include "render/feedback_readback.h"

#include <cstring>

#include "render/internal/gl.h"
#include "render/mesh_buffers.h"

namespace render {

bool FeedbackReadback::create(int vertexCount) {
    if (!m_buffer.create(GL_TRANSFORM_FEEDBACK_BUFFER)) return false;
    m_vertexCount = vertexCount;
    m_buffer.allocate(nullptr, static_cast<size_t>(vertexCount) * 6 * sizeof(float),
                      GL_STREAM_READ);
    return true;
}

void FeedbackReadback::release() {
    m_buffer.release();
    m_vertexCount = 0;
}

void FeedbackReadback::runPass(const MeshBuffers& mesh) {
    auto* f = internal::gl();
    mesh.bind();
    f->glEnable(GL_RASTERIZER_DISCARD);
    f->glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, m_buffer.id());
    f->glBeginTransformFeedback(GL_POINTS);
    mesh.drawPoints();
    f->glEndTransformFeedback();
    f->glDisable(GL_RASTERIZER_DISCARD);
}

bool FeedbackReadback::run(const MeshBuffers& mesh) {
    auto* f = internal::gl();
    if (!f || !isCreated()) return false;
    runPass(mesh);
    f->glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    f->glFinish();
    internal::checkGlError("render::FeedbackReadback::run()");
    return true;
}

bool FeedbackReadback::capture(const MeshBuffers& mesh, std::span<glm::vec3> positions,
                               std::span<glm::vec3> normals) {
    auto* f = internal::gl();
    const size_t n = static_cast<size_t>(m_vertexCount);
    if (!f || !isCreated() || positions.size() != n || (!normals.empty() && normals.size() != n))
        return false;
    runPass(mesh);
    // Mapping waits for the capture to finish; interleaved (position, normal) per vertex.
    const auto* data = static_cast<const float*>(
        f->glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                            static_cast<GLsizeiptr>(n * 6 * sizeof(float)), GL_MAP_READ_BIT));
    if (!data) return false;
    for (size_t v = 0; v < n; ++v) {
        std::memcpy(&positions[v], data + 6 * v, 3 * sizeof(float));
        if (!normals.empty()) std::memcpy(&normals[v], data + 6 * v + 3, 3 * sizeof(float));
    }
    f->glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
    f->glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    internal::checkGlError("render::FeedbackReadback::capture()");
    return true;
}

}  // namespace render
