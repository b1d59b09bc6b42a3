#pragma once
// An OpenGL 3.3 core context with no window and no display: EGL on Mesa's surfaceless platform
// (llvmpipe on a machine with no GPU), rendering into a framebuffer object of a chosen size.
#include <cstdint>
#include <string>
#include <vector>

#include "landsite/core/Error.h"
#include "landsite/core/Image.h"
#include "landsite/render/MultisampledFramebuffer.h"

namespace landsite {

// Thrown when this machine has no usable EGL at all (no libEGL, no surfaceless platform, no
// display); tests skip on it. Other failures (a context that cannot be made) are plain Error.
class EglUnavailable : public Error {
public:
    using Error::Error;
};

struct OffscreenOptions {
    int width = 640, height = 480;
    int samples = 4;  // multisampling of the colour buffer (0: none); resolved by readRgb
    void check() const;  // OptionsError for a size outside 1..16384 or samples outside 0..16
};

class OffscreenContext {
public:
    explicit OffscreenContext(const OffscreenOptions& options = {});
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    // Makes the context current on this thread and binds the drawing framebuffer.
    void bind();
    // Reallocates the framebuffer at a new size (binds it).
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    unsigned framebuffer() const;  // the GL name of the framebuffer to draw into

    // Resolves the multisampled picture into the buffer it is read from, as readRgb does (and as
    // a window's copy of a view does), and waits for the GL: what a finished frame costs beyond
    // its drawing. Leaves the drawing framebuffer bound.
    void resolveAndFinish();
    // Waits for the GL and reads the picture back as 8-bit RGB, top row first (as a PNG) or, with
    // BottomFirst, as GL holds it, for an encoder that takes that order (no flipped copy).
    std::vector<std::uint8_t> readRgb(RowOrder order = RowOrder::TopFirst);
    std::string glRenderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

private:
    void createFramebuffer();

    int width_ = 0, height_ = 0, samples_ = 0;
    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    MultisampledFramebuffer framebuffer_;  // released before the context goes
};

}  // namespace landsite
