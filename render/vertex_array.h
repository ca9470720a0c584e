#pragma once
// render::VertexArray: one vertex array object, move-only RAII (see gl_buffer.h for the
// empty state and context rules, which are the same).

#include <QtGui/qopengl.h>
#include <cstddef>

namespace render {

class VertexArray {
public:
    VertexArray() = default;
    ~VertexArray();
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;
    VertexArray(VertexArray&& other) noexcept;
    VertexArray& operator=(VertexArray&& other) noexcept;

    bool create();  // false without a current context
    void release();
    bool isCreated() const { return m_id != 0; }
    GLuint id() const { return m_id; }

    void bind() const;
    static void unbind();

    // Attribute `location` reads from the currently bound GL_ARRAY_BUFFER (VAO bound).
    // Float attributes (normalised integers included):
    static void floatAttribute(GLuint location, int components, GLenum type, int stride,
                               std::size_t offset, bool normalized = false);
    // Integer attributes, read by the shader as ivec/uvec (glVertexAttribIPointer):
    static void intAttribute(GLuint location, int components, GLenum type, int stride,
                             std::size_t offset);

private:
    GLuint m_id = 0;
};

}  // namespace render
