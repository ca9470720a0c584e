#pragma once
// render::Texture: one 2D RGBA8 texture with mipmaps, move-only RAII (empty state and
// context rules as in gl_buffer.h).

#include <QtGui/qopengl.h>
#include <QImage>

namespace render {

class Texture {
public:
    Texture() = default;
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;

    // Uploads `image` (any format; converted to RGBA8, flipped so that uv (0,0) is the
    // image's bottom-left as in OpenGL/OFF conventions), repeat wrapping, trilinear
    // filtering. False without a current context or for a null image.
    bool create(const QImage& image);
    void release();
    bool isCreated() const { return m_id != 0; }
    GLuint id() const { return m_id; }
    void bind(int unit) const;

private:
    GLuint m_id = 0;
};

// A grey/white checker with a coloured grid, used when the character has no texture file:
// it shows how UVs stretch as clearly as a real texture would.
QImage checkerImage(int size = 256, int cells = 8);

}  // namespace render
