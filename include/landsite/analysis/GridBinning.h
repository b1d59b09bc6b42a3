#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "landsite/core/Scene.h"

namespace landsite {

// The points of a scene sorted by grid cell in one counting sort. Cell (r, c) holds the points
// whose column j is in [c*W/C, (c+1)*W/C) and row i in [r*H/R, (r+1)*H/R), i.e. c = j*C/W and
// r = i*R/H in integer arithmetic. Points outside the image are left out. The cost is linear in
// the points whatever the grid; the thesis scanned every point for every cell.
class GridBinning {
public:
    GridBinning() = default;
    // `threads` > 1 splits the passes over the points between that many threads (the result is
    // the same). Throws OptionsError for rows or cols below 1.
    GridBinning(const Scene& scene, int rows, int cols, int threads = 1);
    // The same, reusing this binning's storage (a viewer re-bins every frame).
    void assign(const Scene& scene, int rows, int cols, int threads = 1);

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    // Indices into scene.points of the points in cell (r, c), in their original order.
    std::span<const std::uint32_t> cell(int r, int c) const {
        const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
        return {order_.data() + offsets_[k], order_.data() + offsets_[k + 1]};
    }
    std::size_t cellSize(int r, int c) const { return cell(r, c).size(); }
    // Row-major index r * cols + c of the cell holding scene.points[k], or -1 for a point outside
    // the image (for colouring points by their cell's verdict).
    int cellIndexOf(std::size_t k) const {
        const std::uint32_t cell = cell_of_[k];
        return cell == static_cast<std::uint32_t>(rows_) * static_cast<std::uint32_t>(cols_) ? -1
                                                                                             : static_cast<int>(cell);
    }

    int width() const { return width_; }    // of the image binned
    int height() const { return height_; }
    // The row and column of the cell holding image row i, column j (inside the image).
    int cellRowOf(int i) const { return static_cast<int>(static_cast<std::int64_t>(i) * rows_ / height_); }
    int cellColOf(int j) const { return static_cast<int>(static_cast<std::int64_t>(j) * cols_ / width_); }
    // Pixel bounds of cell (r, c): columns [x0, x1), rows [y0, y1).
    struct PixelBounds {
        int x0, x1, y0, y1;
    };
    PixelBounds pixelBounds(int r, int c) const;

private:
    int rows_ = 0, cols_ = 0, width_ = 0, height_ = 0;
    std::vector<std::uint32_t> offsets_;  // rows*cols + 1
    std::vector<std::uint32_t> order_;    // point indices grouped by cell
    std::vector<std::uint32_t> cell_of_;  // per point: its cell, rows*cols when outside the image
};

}  // namespace landsite
