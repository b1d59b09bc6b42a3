#pragma once
// The framebuffer the 3D/2D view is drawn into before it is copied beside the panel: the renderer
// draws at (0, 0, width, height) of whatever is bound, so the view gets a framebuffer of its own,
// multisampled (4x where the driver allows) so that plane edges and points are smooth.
#include <epoxy/gl.h>

#include "landsite/render/MultisampledFramebuffer.h"

namespace landsite::app {

class OffscreenTarget {
public:
    OffscreenTarget() = default;
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Makes it width x height (re-allocating only when the size changes) and binds it.
    void bind(int width, int height);
    // Copies (resolving the samples) into the default framebuffer with its lower-left corner at
    // (x, y) of that framebuffer, and leaves the default framebuffer bound.
    void blitToWindow(int x, int y) const;
    int samples() const { return samples_; }

private:
    MultisampledFramebuffer framebuffer_;
    int samples_ = 4;  // asked for; after the first allocation, what the driver gave
};

}  // namespace landsite::app
