#pragma once
// The framebuffer a view is drawn into when it is not the window's own: RGBA8 colour and a
// depth-stencil buffer with `samples` samples each (0: none), so that plane edges and points are
// smooth. Multisampled pixels cannot be read directly: resolve() blits them into a single-sample
// buffer first. The viewer's view (app) and the offscreen context (headless) both draw into one.
// A GL context must be current while it lives.
namespace landsite {

class MultisampledFramebuffer {
public:
    MultisampledFramebuffer() = default;
    ~MultisampledFramebuffer();
    MultisampledFramebuffer(const MultisampledFramebuffer&) = delete;
    MultisampledFramebuffer& operator=(const MultisampledFramebuffer&) = delete;

    // (Re)allocates width x height with min(samples, GL_MAX_SAMPLES) samples and leaves it bound;
    // `resolvable` adds the single-sample buffer resolve() reads into. False when the driver calls
    // the result incomplete (some refuse a sample count they advertise).
    bool allocate(int width, int height, int samples, bool resolvable);
    void release();

    unsigned drawFramebuffer() const { return draw_fbo_; }  // the GL name to draw into
    // The framebuffer to read the picture from: the resolve buffer with the samples blitted into
    // it; the draw framebuffer itself where there is none (no samples, or not `resolvable`, whose
    // picture is read by blitting it elsewhere).
    unsigned resolve() const;
    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }  // as allocated, after the driver's limit

private:
    unsigned draw_fbo_ = 0, resolve_fbo_ = 0;
    unsigned color_rb_ = 0, depth_rb_ = 0, resolve_rb_ = 0;
    int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace landsite
