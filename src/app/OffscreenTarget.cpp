#include "OffscreenTarget.h"

#include <algorithm>

#include "landsite/core/Error.h"

namespace landsite::app {

void OffscreenTarget::bind(int width, int height) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (framebuffer_.drawFramebuffer() && width == framebuffer_.width() && height == framebuffer_.height()) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.drawFramebuffer());
        return;
    }
    // 4x where the driver allows; some drivers refuse a sample count they advertise for one
    // format: then none, for good.
    if (!framebuffer_.allocate(width, height, samples_, false)) {
        samples_ = 0;
        if (!framebuffer_.allocate(width, height, 0, false))
            throw Error("the view's offscreen framebuffer is incomplete on this driver");
    }
    samples_ = framebuffer_.samples();
}

void OffscreenTarget::blitToWindow(int x, int y) const {
    const int w = framebuffer_.width(), h = framebuffer_.height();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.drawFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace landsite::app
