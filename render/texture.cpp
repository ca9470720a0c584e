#include "render/texture.h"

#include <QPainter>
#include <QtGlobal>
#include <utility>

#include "render/internal/gl.h"

namespace render {

using internal::gl;

Texture::~Texture() {
    if (m_id && !gl()) qWarning("render::Texture: destroyed without a current context");
    release();
}

Texture::Texture(Texture&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        release();
        m_id = std::exchange(other.m_id, 0);
    }
    return *this;
}

bool Texture::create(const QImage& image) {
    auto* f = gl();
    if (!f || image.isNull()) return false;
    release();
    // OpenGL's first row is the bottom one: flip so uv v = 0 samples the image's bottom.
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888).mirrored();
    f->glGenTextures(1, &m_id);
    f->glBindTexture(GL_TEXTURE_2D, m_id);
    f->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    f->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.width(), rgba.height(), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, rgba.constBits());
    f->glGenerateMipmap(GL_TEXTURE_2D);
    f->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    f->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    f->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    f->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    internal::checkGlError("render::Texture::create()");
    return true;
}

void Texture::release() {
    if (m_id)
        if (auto* f = gl()) f->glDeleteTextures(1, &m_id);
    m_id = 0;
}

void Texture::bind(int unit) const {
    auto* f = gl();
    f->glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    f->glBindTexture(GL_TEXTURE_2D, m_id);
}

QImage checkerImage(int size, int cells) {
    QImage image(size, size, QImage::Format_RGB32);
    const int cell = size / cells;
    QPainter p(&image);
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x)
            p.fillRect(x * cell, y * cell, cell, cell,
                       (x + y) % 2 ? QColor(150, 158, 170) : QColor(206, 200, 186));
    // Thin warm lines every cell, so stretching along both axes is visible.
    p.setPen(QPen(QColor(120, 70, 50), 2));
    for (int i = 0; i <= cells; ++i) {
        p.drawLine(i * cell, 0, i * cell, size);
        p.drawLine(0, i * cell, size, i * cell);
    }
    return image;
}

}  // namespace render
