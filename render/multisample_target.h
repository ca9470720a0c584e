#pragma once
// render::MultisampleTarget: a multisampled colour + depth framebuffer the Renderer draws
// into when antialiasing is on, resolved (glBlitFramebuffer) into whatever framebuffer
// was bound before. Owning the samples here, rather than in the window's surface format,
// lets the viewport switch antialiasing at run time (a QOpenGLWidget's format is fixed
// once shown). Move-only RAII, empty without a context (rules as in gl_buffer.h).

#include <QtGui/qopengl.h>

namespace render {

class MultisampleTarget {
public:
    MultisampleTarget() = default;
    ~MultisampleTarget();
    MultisampleTarget(const MultisampleTarget&) = delete;
    MultisampleTarget& operator=(const MultisampleTarget&) = delete;

    // (Re)creates the storage when the size or sample count changed (only then: nothing
    // is reallocated per frame). `samples` is clamped to GL_MAX_SAMPLES. False when the
    // framebuffer is incomplete or no context is current.
    bool ensure(int width, int height, int samples);
    void release();
    bool isCreated() const { return m_fbo != 0; }
    int samples() const { return m_samples; }

    // Binds the multisampled framebuffer for drawing, remembering the one bound before.
    void begin();
    // Resolves the colour into the framebuffer bound before begin() and binds it again.
    void resolve();

private:
    GLuint m_fbo = 0;
    GLuint m_color = 0;
    GLuint m_depth = 0;
    GLint m_previous = 0;
    int m_width = 0, m_height = 0, m_samples = 0;
    int m_requested = 0;  // before clamping to GL_MAX_SAMPLES
};

}  // namespace render
