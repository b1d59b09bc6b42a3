#include "WindowGeometry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "landsite/render/ColorMap.h"

namespace landsite {

void appendWindowRect(std::vector<UiVertex>& out, float x, float y, float w, float h, float u0, float u1) {
    const float x1 = x + w, y1 = y + h;
    for (const UiVertex& v : {UiVertex{{x, y}, {u0, 0}}, UiVertex{{x1, y}, {u1, 0}}, UiVertex{{x1, y1}, {u1, 1}},
                              UiVertex{{x, y}, {u0, 0}}, UiVertex{{x1, y1}, {u1, 1}}, UiVertex{{x, y1}, {u0, 1}}})
        out.push_back(v);
}

WindowRect boundsOf(std::span<const WindowPoint> points, float margin) {
    WindowRect r{points.front().x, points.front().y, points.front().x, points.front().y};
    for (const WindowPoint& p : points) {
        r.x0 = std::min(r.x0, p.x);
        r.y0 = std::min(r.y0, p.y);
        r.x1 = std::max(r.x1, p.x);
        r.y1 = std::max(r.y1, p.y);
    }
    return {r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin};
}

std::vector<UiVertex> rankLabelRects(const ViewModel& model, std::span<const std::vector<WindowPoint>> ring_windows,
                                     int label_width, int label_height, int width, int height) {
    std::vector<UiVertex> v;
    for (std::size_t k = 0; k < model.rings.size() && k < ring_windows.size(); ++k) {
        const int rank = model.rings[k].rank;
        if (ring_windows[k].empty() || rank < 1 || rank > kTopPickCount) continue;
        const std::optional<WindowPoint> at = placeRankLabel(ring_windows[k], label_width, label_height, width, height);
        if (!at) continue;
        appendWindowRect(v, std::round(at->x), std::round(at->y), static_cast<float>(label_width),
                         static_cast<float>(label_height), static_cast<float>(rank - 1) / kTopPickCount,
                         static_cast<float>(rank) / kTopPickCount);
    }
    return v;
}

std::vector<WindowRect> colorBarAvoidRects(const ViewModel& model, const ViewState& view,
                                           std::span<const std::vector<WindowPoint>> ring_windows, float ring_margin,
                                           const ImagePlacement* image) {
    std::vector<WindowRect> avoid;
    for (const std::vector<WindowPoint>& ring_window : ring_windows)
        if (!ring_window.empty()) avoid.push_back(boundsOf(ring_window, ring_margin));
    if (!image) return avoid;
    for (const CellView& cell : model.cells)
        if (cell.selected || (view.color == ColorMode::TopPicks && cell.pick_rank > 0)) {
            const auto& p = cell.pixels;
            const WindowPoint a = image->toWindow(static_cast<float>(p.x0), static_cast<float>(p.y0));
            const WindowPoint b = image->toWindow(static_cast<float>(p.x1), static_cast<float>(p.y1));
            avoid.push_back({a.x, a.y, b.x, b.y});
        }
    return avoid;
}

}  // namespace landsite
