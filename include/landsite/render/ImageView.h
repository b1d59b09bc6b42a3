#pragma once
// The 2D view's zoom and pan as arithmetic on window rectangles: where the image goes for an
// ImageView, and how the wheel and a drag change the ImageView. GL-free and window-free, so the
// input handlers (app/InputMap) and the renderer share it and tests drive it alone.
#include "landsite/render/ViewState.h"

namespace landsite {

// A rectangle in window pixels, origin top left.
struct ImageRect {
    float x = 0, y = 0, width = 0, height = 0;
};

// The zoom the 2D view allows: from the whole image fitted to the viewport to 32 window pixels of
// fitted image (a 640-pixel image in a 640-pixel window then shows 20 image pixels across).
inline constexpr float kMinImageZoom = 1.0f;
inline constexpr float kMaxImageZoom = 32.0f;
// One wheel notch zooms by this factor (in) or its inverse (out).
inline constexpr float kImageZoomPerNotch = 1.25f;

// Where the image is shown: `fitted` (the image at zoom 1) scaled by view.zoom about its centre,
// then moved by the pan.
ImageRect viewedImageRect(const ImageRect& fitted, const ImageView& view);

// The zoom kept in [kMinImageZoom, kMaxImageZoom] and the pan kept so that the shown image still
// covers the fitted image's centre (the viewport's centre, to half a pixel): however far the
// operator pans, part of the image stays on screen.
ImageView clampImageView(ImageView view);

// Zoomed by `factor` about window point (x, y): the image point under it stays under it, as long as
// the clamp does not step in (zooming in with the point on the image, it never does).
ImageView zoomImageAbout(const ImageView& view, const ImageRect& fitted, float factor, float x, float y);

// Moved by (dx, dy) window pixels (x right, y down): the image follows the cursor, clamped.
ImageView panImage(const ImageView& view, const ImageRect& fitted, float dx, float dy);

}  // namespace landsite
