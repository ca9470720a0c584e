#include "render/vertex_array.h"

#include <QtGlobal>
#include <cstdint>
#include <utility>

#include "render/internal/gl.h"

namespace render {

using internal::gl;

VertexArray::~VertexArray() {
    if (m_id && !gl()) qWarning("render::VertexArray: destroyed without a current context");
    release();
}

VertexArray::VertexArray(VertexArray&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}

VertexArray& VertexArray::operator=(VertexArray&& other) noexcept {
    if (this != &other) {
        release();
        m_id = std::exchange(other.m_id, 0);
    }
    return *this;
}

bool VertexArray::create() {
    auto* f = gl();
    if (!f) return false;
    release();
    f->glGenVertexArrays(1, &m_id);
    return m_id != 0;
}

void VertexArray::release() {
    if (m_id)
        if (auto* f = gl()) f->glDeleteVertexArrays(1, &m_id);
    m_id = 0;
}

void VertexArray::bind() const {
    gl()->glBindVertexArray(m_id);
}
void VertexArray::unbind() {
    gl()->glBindVertexArray(0);
}

void VertexArray::floatAttribute(GLuint location, int components, GLenum type, int stride,
                                 std::size_t offset, bool normalized) {
    auto* f = gl();
    f->glEnableVertexAttribArray(location);
    f->glVertexAttribPointer(location, components, type, normalized ? GL_TRUE : GL_FALSE, stride,
                             reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset)));
}

void VertexArray::intAttribute(GLuint location, int components, GLenum type, int stride,
                               std::size_t offset) {
    auto* f = gl();
    f->glEnableVertexAttribArray(location);
    f->glVertexAttribIPointer(location, components, type, stride,
                              reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset)));
}

}  // namespace render
