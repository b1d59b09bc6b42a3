#pragma once
// The panel's pixels kept from one frame to the next. On a software GL (llvmpipe, the only GL
// of the development machine) rasterising the ImGui panel costs about 5 ms a frame, a sixth of
// a 2D frame, although the panel rarely changes while the view does (a drag, a zoom, live
// frames). So the windows that lie inside the panel's strip are drawn into a texture only when
// what ImGui asks to draw there changes, and the texture is copied into the window every frame;
// everything else (the view's overlays, and popups or tooltips reaching past the strip) is drawn
// every frame, as before. The picture is the same pixel for pixel (a test).
#include <cstddef>
#include <vector>

#include <imgui.h>

#include "landsite/render/MultisampledFramebuffer.h"

namespace landsite::app {

// A frame's draw lists, in ImGui's order (back to front), split at the strip of the
// framebuffer's first strip_px columns: those that draw nothing outside it, and the rest. `cacheable` is
// false when a list of the rest is drawn before one of the strip's and reaches into the strip
// (its pixels there would then be under the strip's, which a copy of the strip drawn first
// cannot give); the frame is then drawn directly.
struct DrawListSplit {
    std::vector<ImDrawList*> strip, rest;
    bool cacheable = true;
};
DrawListSplit splitAtStrip(const ImDrawData& data, int strip_px);

// Everything that decides the strip's pixels, as bytes to compare with the last frame's: the
// display's size and scale, and each list's vertices, indices and commands.
void drawSignature(const ImDrawData& data, const std::vector<ImDrawList*>& lists, std::vector<unsigned char>& out);

class PanelLayer {
public:
    // Draws `data` into the framebuffer bound for drawing, fb_h pixels high, whose left strip_px
    // columns are the panel's (0: no panel, everything drawn directly), and leaves that
    // framebuffer bound. The strip is filled with `background` under the panel, so the caller
    // need not clear it.
    void draw(const ImDrawData& data, int strip_px, int fb_h, const float background[3]);

    int redraws() const { return redraws_; }  // frames whose strip was drawn by ImGui
    int reuses() const { return reuses_; }    // frames whose strip was copied from the texture

private:
    MultisampledFramebuffer cache_;  // no samples: the strip as it was last drawn
    std::vector<unsigned char> signature_, next_signature_;
    bool valid_ = false;
    int redraws_ = 0, reuses_ = 0;
};

}  // namespace landsite::app
