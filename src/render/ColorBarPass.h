#pragma once
// The colour bar in a corner of the window (ColorBarImage draws it on the CPU, placeColorBar picks
// the corner), kept as a texture until the bar or its scale changes. Private to the renderer;
// needs the GL context it was made in.
#include <span>
#include <string>

#include <epoxy/gl.h>

#include "WindowTexturePass.h"
#include "landsite/render/ColorBarImage.h"

namespace landsite {

class ColorBarPass {
public:
    ColorBarPass() = default;
    ~ColorBarPass();
    ColorBarPass(const ColorBarPass&) = delete;
    ColorBarPass& operator=(const ColorBarPass&) = delete;

    // Draws `bar` at the scale for a width x height window in the first corner clear of `avoid`;
    // nothing where the window cannot hold it.
    void draw(const ColorBar& bar, int width, int height, std::span<const WindowRect> avoid,
              const WindowTexturePass& window);

private:
    GLuint texture_ = 0;
    std::string key_;  // what texture_ shows
    ColorBarImage image_;
};

// What a bar drawn at `scale` shows, as a key that changes with any of it: its title, scale and
// threshold.
std::string colorBarKey(const ColorBar& bar, int scale);

}  // namespace landsite
