#include "landsite/analysis/GridBinning.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

// Cell index along one axis for every pixel coordinate: k * cells / pixels, so that one table
// look-up replaces two integer divisions per point.
std::vector<std::uint32_t> cellOfPixel(int pixels, int cells) {
    std::vector<std::uint32_t> table(static_cast<std::size_t>(pixels));
    for (int k = 0; k < pixels; ++k)
        table[static_cast<std::size_t>(k)] =
            static_cast<std::uint32_t>(static_cast<std::int64_t>(k) * cells / pixels);
    return table;
}

}  // namespace

GridBinning::GridBinning(const Scene& scene, int rows, int cols)
    : rows_(rows), cols_(cols), width_(scene.width()), height_(scene.height()) {
    if (rows < 1 || cols < 1) {
        throw OptionsError("--grid must have at least one row and one column, got " + std::to_string(rows) +
                           "x" + std::to_string(cols));
    }
    const std::size_t n = scene.points.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("the scene has too many points for one analysis: " + std::to_string(n));

    const std::size_t cell_count = static_cast<std::size_t>(rows) * cols;
    offsets_.assign(cell_count + 1, 0);
    if (width_ <= 0 || height_ <= 0) return;  // no image: every point is outside it

    const std::vector<std::uint32_t> col_of = cellOfPixel(width_, cols);
    const std::vector<std::uint32_t> row_of = cellOfPixel(height_, rows);

    // Counting sort in two passes over the points, each free of branches on the data.
    // Points outside the image go to a last, extra cell that is cut off at the end.
    const std::uint32_t outside = static_cast<std::uint32_t>(cell_count);
    const std::size_t bins = cell_count + 1;
    std::unique_ptr<std::uint32_t[]> cell_of(new std::uint32_t[n]);
    // Four interleaved histograms: one would make each point of a run of one cell wait for the
    // previous point's increment of the same counter to reach memory.
    std::vector<std::uint32_t> histograms(4 * bins, 0);
    const Point* points = scene.points.data();
    for (std::size_t k = 0; k < n; ++k) {
        const std::int32_t i = points[k].i, j = points[k].j;
        // Unsigned compares reject negatives too.
        const bool inside = static_cast<std::uint32_t>(i) < static_cast<std::uint32_t>(height_) &&
                            static_cast<std::uint32_t>(j) < static_cast<std::uint32_t>(width_);
        const std::uint32_t cell =
            inside ? row_of[static_cast<std::size_t>(inside ? i : 0)] * static_cast<std::uint32_t>(cols) +
                         col_of[static_cast<std::size_t>(inside ? j : 0)]
                   : outside;
        cell_of[k] = cell;
        ++histograms[(k & 3) * bins + cell];
    }
    std::vector<std::uint32_t> next(bins);  // first free slot of each cell
    std::uint32_t total = 0;
    for (std::size_t c = 0; c < bins; ++c) {
        next[c] = total;
        if (c < cell_count) offsets_[c] = total;
        total += histograms[c] + histograms[bins + c] + histograms[2 * bins + c] + histograms[3 * bins + c];
    }
    offsets_[cell_count] = next[outside];

    // The scatter, four points at a time: each takes its cell's slot plus the number of earlier
    // points of the group in the same cell, so the four loads of slots do not wait on each other
    // and the points of a cell keep their order. The last store of a cell's slot is its largest.
    order_.resize(n);
    std::uint32_t* order = order_.data();
    std::uint32_t* slot = next.data();
    std::size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        const std::uint32_t c0 = cell_of[k], c1 = cell_of[k + 1], c2 = cell_of[k + 2], c3 = cell_of[k + 3];
        const std::uint32_t p0 = slot[c0];
        const std::uint32_t p1 = slot[c1] + (c1 == c0);
        const std::uint32_t p2 = slot[c2] + (c2 == c0) + (c2 == c1);
        const std::uint32_t p3 = slot[c3] + (c3 == c0) + (c3 == c1) + (c3 == c2);
        order[p0] = static_cast<std::uint32_t>(k);
        order[p1] = static_cast<std::uint32_t>(k + 1);
        order[p2] = static_cast<std::uint32_t>(k + 2);
        order[p3] = static_cast<std::uint32_t>(k + 3);
        slot[c0] = p0 + 1;
        slot[c1] = p1 + 1;
        slot[c2] = p2 + 1;
        slot[c3] = p3 + 1;
    }
    for (; k < n; ++k) order[slot[cell_of[k]]++] = static_cast<std::uint32_t>(k);
    order_.resize(offsets_[cell_count]);  // drop the points outside the image
}

GridBinning::PixelBounds GridBinning::pixelBounds(int r, int c) const {
    // Cell c holds the columns j with floor(j*C/W) == c, i.e. ceil(c*W/C) <= j < ceil((c+1)*W/C).
    auto ceilDiv = [](std::int64_t a, std::int64_t b) { return static_cast<int>((a + b - 1) / b); };
    PixelBounds b{};
    b.x0 = ceilDiv(static_cast<std::int64_t>(c) * width_, cols_);
    b.x1 = ceilDiv(static_cast<std::int64_t>(c + 1) * width_, cols_);
    b.y0 = ceilDiv(static_cast<std::int64_t>(r) * height_, rows_);
    b.y1 = ceilDiv(static_cast<std::int64_t>(r + 1) * height_, rows_);
    return b;
}

}  // namespace landsite
