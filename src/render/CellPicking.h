#pragma once
// Which cell a click picks, from the cell ids drawn around it (PickTarget reads them back): the
// window of pixels read, the nearest id in it, and the cell an id stands for. GL-free. Private to
// the renderer.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "landsite/render/ViewState.h"

namespace landsite {

inline constexpr int kPickRadius3D = 3;  // pixels a click may miss a point or plane by

// The pixels within `radius` of a click at window pixel (x, y) (origin top left), in GL's rows
// (origin bottom left): [x0, x1) x [y0, y1), clipped to the width x height viewport.
struct PickWindow {
    int x = 0, gl_y = 0;  // the click
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
};
PickWindow pickWindowAround(int x, int y, int radius, int width, int height);

// The id nearest the click among `ids`, the window's pixels row by row from its bottom row;
// 0 (nothing drawn) when every one is 0. Of two as near, the first.
std::uint32_t nearestPickId(std::span<const std::uint32_t> ids, const PickWindow& window);

// The cell of a drawn id (row-major cell index + 1) on a grid of `cell_count` cells `cols` wide;
// nothing for 0 or an id past the grid.
std::optional<CellId> cellOfPickId(std::uint32_t id, std::size_t cell_count, int cols);

}  // namespace landsite
