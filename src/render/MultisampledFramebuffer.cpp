#include "landsite/render/MultisampledFramebuffer.h"

#include <algorithm>

#include <epoxy/gl.h>

namespace landsite {

MultisampledFramebuffer::~MultisampledFramebuffer() { release(); }

void MultisampledFramebuffer::release() {
    const GLuint fbos[2] = {draw_fbo_, resolve_fbo_};
    const GLuint rbs[3] = {color_rb_, depth_rb_, resolve_rb_};
    if (draw_fbo_ || resolve_fbo_) glDeleteFramebuffers(2, fbos);
    if (color_rb_ || depth_rb_ || resolve_rb_) glDeleteRenderbuffers(3, rbs);
    draw_fbo_ = resolve_fbo_ = color_rb_ = depth_rb_ = resolve_rb_ = 0;
}

bool MultisampledFramebuffer::allocate(int width, int height, int samples, bool resolvable) {
    release();
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    width_ = width;
    height_ = height;
    samples_ = std::clamp(samples, 0, static_cast<int>(max_samples));
    glGenFramebuffers(1, &draw_fbo_);
    glGenRenderbuffers(1, &color_rb_);
    glGenRenderbuffers(1, &depth_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width, height);
    bool complete = true;
    if (resolvable && samples_ > 0) {
        glGenFramebuffers(1, &resolve_fbo_);
        glGenRenderbuffers(1, &resolve_rb_);
        glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
        complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
    return complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

unsigned MultisampledFramebuffer::resolve() const {
    if (!resolve_fbo_) return draw_fbo_;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    return resolve_fbo_;
}

}  // namespace landsite
