#include "landsite/headless/OffscreenContext.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace landsite {
namespace {

std::string eglErrorText() {
    char text[32];
    std::snprintf(text, sizeof text, "EGL error 0x%04X", static_cast<unsigned>(eglGetError()));
    return text;
}

// A display with no window system: Mesa's surfaceless platform (software llvmpipe when there is
// no GPU), else the first EGL device, else whatever the default display is.
EGLDisplay openDisplay() {
    if (!epoxy_has_egl()) throw EglUnavailable("no libEGL on this machine (install libegl1 and Mesa)");
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool platform_ext = client && epoxy_extension_in_string(client, "EGL_EXT_platform_base");
    EGLDisplay display = EGL_NO_DISPLAY;
    if (platform_ext && epoxy_extension_in_string(client, "EGL_MESA_platform_surfaceless"))
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY && platform_ext &&
        epoxy_extension_in_string(client, "EGL_EXT_platform_device") &&
        epoxy_extension_in_string(client, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT device = nullptr;
        EGLint count = 0;
        if (eglQueryDevicesEXT(1, &device, &count) && count > 0)
            display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    }
    if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) throw EglUnavailable("EGL finds no display (" + eglErrorText() + ")");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        throw EglUnavailable("EGL cannot initialise a display (" + eglErrorText() + ")");
    return display;
}

}  // namespace

void OffscreenOptions::check() const {
    if (width < 1 || width > 16384 || height < 1 || height > 16384)
        throw OptionsError("offscreen size " + std::to_string(width) + " x " + std::to_string(height) +
                           " is outside 1..16384");
    if (samples < 0 || samples > 16)
        throw OptionsError("multisampling " + std::to_string(samples) + " is outside 0..16");
}

OffscreenContext::OffscreenContext(const OffscreenOptions& options) {
    options.check();
    width_ = options.width;
    height_ = options.height;
    samples_ = options.samples;
    EGLDisplay display = openDisplay();
    display_ = display;
    if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context"))
        throw EglUnavailable("this EGL cannot make a context current without a surface "
                             "(EGL_KHR_surfaceless_context missing)");
    if (!eglBindAPI(EGL_OPENGL_API)) throw Error("EGL has no desktop OpenGL (" + eglErrorText() + ")");

    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    const bool no_config = epoxy_has_egl_extension(display, "EGL_KHR_no_config_context");
    if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1) {
        if (!no_config) throw Error("EGL offers no OpenGL configuration (" + eglErrorText() + ")");
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                      EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT)
        throw Error("EGL cannot create an OpenGL 3.3 core context (" + eglErrorText() + ")");
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        throw Error("EGL cannot make the context current (" + eglErrorText() + ")");
    }
    createFramebuffer();
}

OffscreenContext::~OffscreenContext() {
    auto display = static_cast<EGLDisplay>(display_);
    auto context = static_cast<EGLContext>(context_);
    if (context != EGL_NO_CONTEXT && context) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
        framebuffer_.release();
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
    }
    // No eglTerminate: the display is shared by every context of the process (EGL hands out one
    // per platform), and terminating it would kill another OffscreenContext still in use.
}

void OffscreenContext::createFramebuffer() {
    if (!framebuffer_.allocate(width_, height_, samples_, true))
        throw Error("the offscreen framebuffer (" + std::to_string(width_) + " x " + std::to_string(height_) +
                    ") is incomplete");
    glViewport(0, 0, width_, height_);
}

void OffscreenContext::bind() {
    eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                   static_cast<EGLContext>(context_));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.drawFramebuffer());
    glViewport(0, 0, width_, height_);
}

void OffscreenContext::resize(int width, int height) {
    OffscreenOptions check{width, height, samples_};
    check.check();
    bind();
    if (width == width_ && height == height_) return;
    width_ = width;
    height_ = height;
    createFramebuffer();
}

unsigned OffscreenContext::framebuffer() const { return framebuffer_.drawFramebuffer(); }

void OffscreenContext::resolveAndFinish() {
    bind();
    framebuffer_.resolve();
    glFinish();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.drawFramebuffer());
}

std::vector<std::uint8_t> OffscreenContext::readRgb(RowOrder order) {
    bind();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.resolve());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const std::size_t row = static_cast<std::size_t>(width_) * 3;
    std::vector<std::uint8_t> bottom_up(row * height_);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.drawFramebuffer());
    if (order == RowOrder::BottomFirst) return bottom_up;
    std::vector<std::uint8_t> top_down(bottom_up.size());
    for (int y = 0; y < height_; ++y)
        std::memcpy(&top_down[row * y], &bottom_up[row * (height_ - 1 - y)], row);
    return top_down;
}

std::string OffscreenContext::glRenderer() const {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return text ? text : "";
}

}  // namespace landsite
