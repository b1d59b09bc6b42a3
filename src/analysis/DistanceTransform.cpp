#include "landsite/analysis/DistanceTransform.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace landsite {
namespace {

// Stands for "no blocked cell" in the squared distances: above any squared distance on a grid of
// 1002 x 1002, and small enough that adding q^2 to it stays exact, so parabola intersections stay
// numbers.
constexpr double kFar = 1e12;

// One dimension of the squared Euclidean distance transform of sampled function f (Felzenszwalb &
// Huttenlocher 2012): d[q] = min_p (q - p)^2 + f[p], f read with `stride`, d written contiguously.
// v, z are scratch of n and n + 1 entries.
void distanceTransform1d(const double* f, int n, std::ptrdiff_t stride, double* d, int* v, double* z) {
    int k = 0;
    v[0] = 0;
    z[0] = -std::numeric_limits<double>::infinity();
    z[1] = std::numeric_limits<double>::infinity();
    auto at = [&](int q) { return f[q * stride]; };
    for (int q = 1; q < n; ++q) {
        // Drop the parabolas that q's parabola hides; z[0] = -inf stops the loop at the first.
        double s = 0;
        for (;;) {
            const int p = v[k];
            s = ((at(q) + double(q) * q) - (at(p) + double(p) * p)) / (2.0 * q - 2.0 * p);
            if (s > z[k]) break;
            --k;
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = std::numeric_limits<double>::infinity();
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < q) ++k;
        const double dq = q - v[k];
        d[q] = dq * dq + at(v[k]);
    }
}

}  // namespace

std::vector<double> squaredDistancesToBlocked(std::span<const std::uint8_t> blocked, int rows, int cols,
                                              bool edge_blocks) {
    // The ring around the grid stands for the edge: blocked, or as far as anything can be. It is
    // not stored: each line is transformed with the ring's two cells at its ends, the same values
    // in the same places as a padded grid's, so the distances are those of the padded grid (whose
    // ring columns stay the edge's value through the pass down the columns), without a second
    // grid of doubles to fill and copy out of.
    const double edge = edge_blocks ? 0.0 : kFar;
    std::vector<double> out(static_cast<std::size_t>(rows) * cols);
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = blocked[c] ? 0.0 : kFar;
    const std::size_t longest = static_cast<std::size_t>(std::max(rows, cols)) + 2;
    std::vector<int> v(longest);
    std::vector<double> z(longest + 1);
    // Down the columns, kColumns at a time: each row's stretch of them is one cache line, read
    // into lines of their own (the ring's cells at both ends) and written back the same way,
    // where a column on its own would read a line for every value.
    constexpr int kColumns = 8;
    const std::size_t stride = static_cast<std::size_t>(rows) + 2;
    std::vector<double> lines(kColumns * stride), line(longest);
    for (int c0 = 0; c0 < cols; c0 += kColumns) {
        const int block = std::min(kColumns, cols - c0);
        for (int b = 0; b < block; ++b) lines[b * stride] = lines[b * stride + rows + 1] = edge;
        for (int r = 0; r < rows; ++r) {
            const double* in = out.data() + static_cast<std::size_t>(r) * cols + c0;
            for (int b = 0; b < block; ++b) lines[b * stride + r + 1] = in[b];
        }
        for (int b = 0; b < block; ++b) {
            distanceTransform1d(lines.data() + b * stride, rows + 2, 1, line.data(), v.data(), z.data());
            std::copy(line.begin(), line.begin() + rows + 2, lines.begin() + b * stride);
        }
        for (int r = 0; r < rows; ++r) {
            double* o = out.data() + static_cast<std::size_t>(r) * cols + c0;
            for (int b = 0; b < block; ++b) o[b] = lines[b * stride + r + 1];
        }
    }
    // Then along the rows, each with the ring's two cells at its ends.
    std::vector<double> ends(longest);
    for (int r = 0; r < rows; ++r) {
        double* row = out.data() + static_cast<std::size_t>(r) * cols;
        ends[0] = ends[static_cast<std::size_t>(cols) + 1] = edge;
        std::copy(row, row + cols, ends.begin() + 1);
        distanceTransform1d(ends.data(), cols + 2, 1, line.data(), v.data(), z.data());
        std::copy(line.begin() + 1, line.begin() + cols + 1, row);
    }
    return out;
}

}  // namespace landsite
