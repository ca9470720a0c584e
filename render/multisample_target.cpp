#include "render/multisample_target.h"

#include <QtGlobal>
#include <algorithm>

#include "render/internal/gl.h"

namespace render {

MultisampleTarget::~MultisampleTarget() {
    if (m_fbo && !internal::hasCurrentContext())
        qWarning("render::MultisampleTarget: destroyed without a current context, leaking %u",
                 m_fbo);
    release();
}

bool MultisampleTarget::ensure(int width, int height, int samples) {
    auto* f = internal::gl();
    if (!f) return false;
    if (m_fbo && width == m_width && height == m_height && samples == m_requested)
        return true;  // every frame
    release();
    GLint maxSamples = 0;
    f->glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const int requested = samples;
    samples = std::clamp(samples, 1, std::max(maxSamples, 1));
    GLint previousRenderbuffer = 0;
    f->glGetIntegerv(GL_RENDERBUFFER_BINDING, &previousRenderbuffer);
    GLint previousFramebuffer = 0;
    f->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
    f->glGenRenderbuffers(1, &m_color);
    f->glBindRenderbuffer(GL_RENDERBUFFER, m_color);
    f->glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    f->glGenRenderbuffers(1, &m_depth);
    f->glBindRenderbuffer(GL_RENDERBUFFER, m_depth);
    f->glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width,
                                        height);
    f->glGenFramebuffers(1, &m_fbo);
    f->glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    f->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color);
    f->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 m_depth);
    const bool complete = f->glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    f->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    f->glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(previousRenderbuffer));
    internal::checkGlError("render::MultisampleTarget::ensure()");
    if (!complete) {
        release();
        return false;
    }
    m_width = width;
    m_height = height;
    m_samples = samples;
    m_requested = requested;
    return true;
}

void MultisampleTarget::release() {
    if (auto* f = internal::gl()) {
        if (m_fbo) f->glDeleteFramebuffers(1, &m_fbo);
        if (m_color) f->glDeleteRenderbuffers(1, &m_color);
        if (m_depth) f->glDeleteRenderbuffers(1, &m_depth);
    }
    m_fbo = m_color = m_depth = 0;
    m_width = m_height = m_samples = m_requested = 0;
}

void MultisampleTarget::begin() {
    auto* f = internal::gl();
    f->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_previous);
    f->glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
}

void MultisampleTarget::resolve() {
    auto* f = internal::gl();
    f->glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_previous));
    f->glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
    f->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(m_previous));
}

}  // namespace render
