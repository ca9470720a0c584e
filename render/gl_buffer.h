#pragma once
// render::Buffer: one OpenGL buffer object, move-only RAII.
//
// The default-constructed Buffer is empty (id 0) and needs no context, so owners can hold
// one before initializeGL(). Every other method requires a current 3.3 context: the one
// (or one sharing with the one) the buffer was created in. Destroying a non-empty buffer
// deletes it when a context is current; otherwise the name is leaked with a warning (the
// owner should have called release() from its cleanup()).

#include <QtGui/qopengl.h>
#include <cstddef>

namespace render {

class Buffer {
public:
    Buffer() = default;
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;

    // A new buffer name for `target` (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER,
    // GL_UNIFORM_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER; GL_SHADER_STORAGE_BUFFER in 4.3). False
    // without a current context.
    bool create(GLenum target);
    // Deletes the buffer (context current) and returns to the empty state.
    void release();

    bool isCreated() const { return m_id != 0; }
    GLuint id() const { return m_id; }
    GLenum target() const { return m_target; }
    std::size_t size() const { return m_size; }

    void bind() const;
    // (Re)allocates `bytes` bytes with `usage`, copying `data` when non-null.
    void allocate(const void* data, std::size_t bytes, GLenum usage);
    // Copies `bytes` bytes to `offset`; the range must lie inside size().
    void write(std::size_t offset, const void* data, std::size_t bytes);
    // Copies `bytes` bytes from `offset` into `data` (glGetBufferSubData: waits for the
    // GPU writes ordered before it); the range must lie inside size().
    void read(std::size_t offset, void* data, std::size_t bytes) const;
    // Start of a streaming update: orphans the old storage with glBufferData(nullptr) of
    // the same size and usage, so the driver can hand out fresh memory while the GPU still
    // reads last frame's (no sync stall); follow with write(). The buffer name and size stay
    // the same: the application reallocates nothing per frame.
    void orphan();

private:
    GLuint m_id = 0;
    GLenum m_target = 0;
    GLenum m_usage = 0;
    std::size_t m_size = 0;
};

}  // namespace render
