#include "render/gl_buffer.h"

#include <QtGlobal>
#include <utility>

#include "render/internal/gl.h"

namespace render {

using internal::gl;

Buffer::~Buffer() {
    if (m_id && !gl())
        qWarning("render::Buffer: destroyed without a current context, leaking %u", m_id);
    release();
}

Buffer::Buffer(Buffer&& other) noexcept
    : m_id(std::exchange(other.m_id, 0)),
      m_target(other.m_target),
      m_usage(other.m_usage),
      m_size(std::exchange(other.m_size, 0)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        m_id = std::exchange(other.m_id, 0);
        m_target = other.m_target;
        m_usage = other.m_usage;
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

bool Buffer::create(GLenum target) {
    auto* f = gl();
    if (!f) return false;
    release();
    f->glGenBuffers(1, &m_id);
    m_target = target;
    return m_id != 0;
}

void Buffer::release() {
    if (m_id)
        if (auto* f = gl()) f->glDeleteBuffers(1, &m_id);
    m_id = 0;
    m_size = 0;
}

void Buffer::bind() const {
    gl()->glBindBuffer(m_target, m_id);
}

void Buffer::allocate(const void* data, std::size_t bytes, GLenum usage) {
    auto* f = gl();
    f->glBindBuffer(m_target, m_id);
    f->glBufferData(m_target, static_cast<GLsizeiptr>(bytes), data, usage);
    m_size = bytes;
    m_usage = usage;
    internal::checkGlError("render::Buffer::allocate()");
}

void Buffer::write(std::size_t offset, const void* data, std::size_t bytes) {
    Q_ASSERT(offset + bytes <= m_size);
    auto* f = gl();
    f->glBindBuffer(m_target, m_id);
    f->glBufferSubData(m_target, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes),
                       data);
}

void Buffer::read(std::size_t offset, void* data, std::size_t bytes) const {
    Q_ASSERT(offset + bytes <= m_size);
    auto* f = gl();
    f->glBindBuffer(m_target, m_id);
    f->glGetBufferSubData(m_target, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes),
                          data);
}

void Buffer::orphan() {
    auto* f = gl();
    f->glBindBuffer(m_target, m_id);
    f->glBufferData(m_target, static_cast<GLsizeiptr>(m_size), nullptr, m_usage);
}

}  // namespace render
