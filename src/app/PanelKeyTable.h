#pragma once
// The table of keys and mouse: in the panel's "Keys and mouse" section and in the help overlay
// (H). Where its gap goes and the overlay's size are worked out apart from ImGui.
#include <cstddef>
#include <span>

#include "ViewerPanel.h"

namespace landsite::app {

// Table 1's rows, then a gap, then the viewer's own; `width` 0 fills the window.
void drawKeyTable(float width);

// The first row after Table 1's, before which the table leaves its gap (bindings.size() when
// every row is Table 1's).
std::size_t firstViewerOwnBinding(std::span<const KeyBinding> bindings);

// The help overlay's size in screen coordinates: 40 x 44 font heights, less a font height's margin
// each side where the view is smaller, but never under 200 x 150.
struct OverlaySize {
    float width = 0, height = 0;
};
OverlaySize helpOverlaySize(float font_size, float view_width, float window_height);

}  // namespace landsite::app
