#include "CellPicking.h"

#include <algorithm>

namespace landsite {

PickWindow pickWindowAround(int x, int y, int radius, int width, int height) {
    PickWindow w;
    w.x = x;
    w.gl_y = height - 1 - y;  // GL rows count from the bottom
    w.x0 = std::max(x - radius, 0);
    w.y0 = std::max(w.gl_y - radius, 0);
    w.x1 = std::min(x + radius + 1, width);
    w.y1 = std::min(w.gl_y + radius + 1, height);
    return w;
}

std::uint32_t nearestPickId(std::span<const std::uint32_t> ids, const PickWindow& window) {
    std::uint32_t best = 0;
    int best_d2 = 1 << 30;
    for (int py = window.y0; py < window.y1; ++py)
        for (int px = window.x0; px < window.x1; ++px) {
            const auto k = static_cast<std::size_t>((py - window.y0) * window.width() + (px - window.x0));
            const std::uint32_t id = ids[k];
            const int d2 = (px - window.x) * (px - window.x) + (py - window.gl_y) * (py - window.gl_y);
            if (id != 0 && d2 < best_d2) {
                best = id;
                best_d2 = d2;
            }
        }
    return best;
}

std::optional<CellId> cellOfPickId(std::uint32_t id, std::size_t cell_count, int cols) {
    if (id == 0 || id > cell_count || cols <= 0) return std::nullopt;
    const int index = static_cast<int>(id - 1);
    return CellId{index / cols, index % cols};
}

}  // namespace landsite
