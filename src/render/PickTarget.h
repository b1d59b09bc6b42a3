#pragma once
// Where picking draws: an offscreen R32UI buffer of cell ids with its depth buffer, the size of the
// viewport, rasterised only around the click (CellPicking says which pixels and reads the ids).
// Private to the renderer; needs the GL context it was made in.
#include <cstdint>
#include <vector>

#include <epoxy/gl.h>

#include "CellPicking.h"

namespace landsite {

// Restores the framebuffer bindings, viewport and scissor that pick() found.
class SavedTargets {
public:
    SavedTargets();
    ~SavedTargets();
    SavedTargets(const SavedTargets&) = delete;
    SavedTargets& operator=(const SavedTargets&) = delete;

private:
    GLint draw_ = 0, read_ = 0, viewport_[4] = {0, 0, 0, 0};
    GLboolean scissor_ = GL_FALSE;
};

class PickTarget {
public:
    PickTarget() = default;
    ~PickTarget();
    PickTarget(const PickTarget&) = delete;
    PickTarget& operator=(const PickTarget&) = delete;

    // Binds the id buffer at width x height (made or resized as needed; throws Error where this
    // GL cannot render to R32UI), clears `window` to 0 (no cell) and the far depth, and leaves the
    // scissor on it with blending off, for the passes to draw ids.
    void bind(int width, int height, const PickWindow& window);
    // The ids drawn in `window`, row by row from its bottom row (as nearestPickId reads them).
    std::vector<std::uint32_t> read(const PickWindow& window) const;

private:
    void prepare(int width, int height);

    GLuint fbo_ = 0, ids_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace landsite
