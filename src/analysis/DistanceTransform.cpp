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

// Squared centre-to-centre distances to the nearest blocked cell, in place, on a grid padded by a
// ring of blocked cells: `padded` holds 0 for blocked and kFar for free on entry.
void squaredDistancesInPlace(std::vector<double>& padded, int padded_rows, int padded_cols) {
    const int longest = std::max(padded_rows, padded_cols);
    std::vector<int> v(static_cast<std::size_t>(longest));
    std::vector<double> z(static_cast<std::size_t>(longest) + 1);
    std::vector<double> line(static_cast<std::size_t>(longest));
    for (int c = 0; c < padded_cols; ++c) {  // down the columns
        distanceTransform1d(padded.data() + c, padded_rows, padded_cols, line.data(), v.data(), z.data());
        for (int r = 0; r < padded_rows; ++r)
            padded[static_cast<std::size_t>(r) * padded_cols + c] = line[static_cast<std::size_t>(r)];
    }
    for (int r = 0; r < padded_rows; ++r) {  // then along the rows
        double* row = padded.data() + static_cast<std::size_t>(r) * padded_cols;
        distanceTransform1d(row, padded_cols, 1, line.data(), v.data(), z.data());
        std::copy(line.begin(), line.begin() + padded_cols, row);
    }
}

}  // namespace

std::vector<double> squaredDistancesToBlocked(std::span<const std::uint8_t> blocked, int rows, int cols,
                                              bool edge_blocks) {
    // A ring around the grid stands for the edge: blocked, or as far as anything can be.
    const int pr = rows + 2, pc = cols + 2;
    std::vector<double> grid(static_cast<std::size_t>(pr) * pc, edge_blocks ? 0.0 : kFar);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)] =
                blocked[static_cast<std::size_t>(r) * cols + c] ? 0.0 : kFar;
    squaredDistancesInPlace(grid, pr, pc);
    std::vector<double> out(static_cast<std::size_t>(rows) * cols);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            out[static_cast<std::size_t>(r) * cols + c] = grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)];
    return out;
}

}  // namespace landsite
