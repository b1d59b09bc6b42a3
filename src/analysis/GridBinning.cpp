#include "landsite/analysis/GridBinning.h"

#include <algorithm>
#include <limits>
#include <string>
#include <thread>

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

// Interleaved histograms per chunk: with one, each point of a run of one cell (a stereo cloud
// comes row by row, so runs are the rule) would wait for the previous point's increment of the
// same counter. Four cost 16 bytes a cell, so very fine grids, whose runs are short, use one.
constexpr std::size_t kLanedBinsLimit = 1u << 16;

// Runs `work(chunk)` for chunks 0..chunks-1, chunk 0 on the calling thread.
template <class Work>
void onThreads(int chunks, Work work) {
    std::vector<std::jthread> helpers;
    for (int t = 1; t < chunks; ++t) helpers.emplace_back(work, t);
    work(0);
}

}  // namespace

GridBinning::GridBinning(const Scene& scene, int rows, int cols, int threads) {
    assign(scene, rows, cols, threads);
}

void GridBinning::assign(const Scene& scene, int rows, int cols, int threads) {
    if (rows < 1 || cols < 1) {
        throw OptionsError("--grid must have at least one row and one column, got " + std::to_string(rows) +
                           "x" + std::to_string(cols));
    }
    const std::size_t n = scene.points.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("the scene has too many points for one analysis: " + std::to_string(n));

    rows_ = rows;
    cols_ = cols;
    width_ = scene.width();
    height_ = scene.height();
    const std::size_t cell_count = static_cast<std::size_t>(rows) * cols;
    offsets_.assign(cell_count + 1, 0);
    order_.clear();
    // Kept with the binning rather than thrown away: a transient buffer of this size is what makes
    // an allocator hand memory back to the system and fault it in again on every frame.
    cell_of_.resize(n);
    if (width_ <= 0 || height_ <= 0) {  // no image: every point is outside it
        std::fill(cell_of_.begin(), cell_of_.end(), static_cast<std::uint32_t>(cell_count));
        return;
    }

    const std::vector<std::uint32_t> col_of = cellOfPixel(width_, cols);
    const std::vector<std::uint32_t> row_of = cellOfPixel(height_, rows);

    // Counting sort: a pass that finds and counts each point's cell, prefix sums, a pass that
    // writes each point's index into its cell's next slot. Both passes are free of branches on
    // the data. Points outside the image go to a last, extra cell that is cut off at the end.
    // With several threads each takes a contiguous chunk of the points and its own counts; a
    // chunk's slots in a cell follow those of the chunks before it, so the order is kept.
    const std::uint32_t outside = static_cast<std::uint32_t>(cell_count);
    const std::size_t bins = cell_count + 1;
    const std::size_t lanes = bins <= kLanedBinsLimit ? 4 : 1;
    const int chunks = static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1,
                                                                std::max<std::size_t>(1, n / 4096)));
    auto chunkBegin = [&](int t) { return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(chunks); };

    std::uint32_t* cell_of = cell_of_.data();
    // Per chunk: `lanes` histograms of `bins` counters, then reused as the chunk's next slots.
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(chunks) * lanes * bins, 0);
    const Point* points = scene.points.data();
    const std::uint32_t width = static_cast<std::uint32_t>(width_), height = static_cast<std::uint32_t>(height_);
    const std::uint32_t ucols = static_cast<std::uint32_t>(cols);
    const std::size_t lane_mask = lanes - 1;

    auto countChunk = [&](int t) {
        std::uint32_t* histograms = counts.data() + static_cast<std::size_t>(t) * lanes * bins;
        for (std::size_t k = chunkBegin(t), end = chunkBegin(t + 1); k < end; ++k) {
            const std::int32_t i = points[k].i, j = points[k].j;
            // Unsigned compares reject negatives too.
            const bool inside = static_cast<std::uint32_t>(i) < height && static_cast<std::uint32_t>(j) < width;
            const std::uint32_t cell = inside ? row_of[static_cast<std::size_t>(inside ? i : 0)] * ucols +
                                                    col_of[static_cast<std::size_t>(inside ? j : 0)]
                                              : outside;
            cell_of[k] = cell;
            ++histograms[(k & lane_mask) * bins + cell];
        }
    };
    onThreads(chunks, countChunk);

    // Prefix sums over cells, and within a cell over chunks: each chunk's first slot per cell.
    std::uint32_t total = 0;
    for (std::size_t c = 0; c < bins; ++c) {
        if (c < cell_count) offsets_[c] = total;
        for (int t = 0; t < chunks; ++t) {
            std::uint32_t* histograms = counts.data() + static_cast<std::size_t>(t) * lanes * bins;
            std::uint32_t in_chunk = 0;
            for (std::size_t lane = 0; lane < lanes; ++lane) in_chunk += histograms[lane * bins + c];
            histograms[c] = total;  // lane 0 becomes the chunk's next slot
            total += in_chunk;
        }
    }
    offsets_[cell_count] = counts[outside];  // chunk 0's first slot among the outside points

    // Four points at a time: each takes its cell's slot plus the number of earlier points of the
    // group in the same cell, so the four slot loads need not wait on each other's stores, and
    // the last store to a cell's slot is its largest.
    order_.resize(n);
    auto scatterChunk = [&](int t) {
        std::uint32_t* order = order_.data();
        std::uint32_t* slot = counts.data() + static_cast<std::size_t>(t) * lanes * bins;
        std::size_t k = chunkBegin(t);
        const std::size_t end = chunkBegin(t + 1);
        for (; k + 4 <= end; k += 4) {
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
        for (; k < end; ++k) order[slot[cell_of[k]]++] = static_cast<std::uint32_t>(k);
    };
    onThreads(chunks, scatterChunk);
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
