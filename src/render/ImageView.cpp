#include "landsite/render/ImageView.h"

#include <algorithm>

namespace landsite {

ImageRect viewedImageRect(const ImageRect& fitted, const ImageView& view) {
    ImageRect r;
    r.width = fitted.width * view.zoom;
    r.height = fitted.height * view.zoom;
    r.x = fitted.x + fitted.width * (0.5f + view.pan_x) - 0.5f * r.width;
    r.y = fitted.y + fitted.height * (0.5f + view.pan_y) - 0.5f * r.height;
    return r;
}

ImageView clampImageView(ImageView view) {
    view.zoom = std::clamp(view.zoom, kMinImageZoom, kMaxImageZoom);
    // The shown image spans zoom fitted widths about centre + pan: it covers the fitted centre
    // while |pan| <= zoom / 2.
    const float reach = 0.5f * view.zoom;
    view.pan_x = std::clamp(view.pan_x, -reach, reach);
    view.pan_y = std::clamp(view.pan_y, -reach, reach);
    return view;
}

ImageView zoomImageAbout(const ImageView& view, const ImageRect& fitted, float factor, float x, float y) {
    if (fitted.width <= 0 || fitted.height <= 0) return view;
    ImageView zoomed = view;
    zoomed.zoom = std::clamp(view.zoom * factor, kMinImageZoom, kMaxImageZoom);
    // The shown image scales about (x, y) by the zoom's change: its centre, fitted centre + pan,
    // moves to (x, y) + (centre - (x, y)) * ratio.
    const float ratio = zoomed.zoom / view.zoom;
    const float cx = fitted.x + 0.5f * fitted.width, cy = fitted.y + 0.5f * fitted.height;
    zoomed.pan_x = ((x - cx) * (1.0f - ratio)) / fitted.width + view.pan_x * ratio;
    zoomed.pan_y = ((y - cy) * (1.0f - ratio)) / fitted.height + view.pan_y * ratio;
    return clampImageView(zoomed);
}

ImageView panImage(const ImageView& view, const ImageRect& fitted, float dx, float dy) {
    if (fitted.width <= 0 || fitted.height <= 0) return view;
    ImageView panned = view;
    panned.pan_x += dx / fitted.width;
    panned.pan_y += dy / fitted.height;
    return clampImageView(panned);
}

}  // namespace landsite
