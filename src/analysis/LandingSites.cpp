#include "landsite/analysis/LandingSites.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

double clearanceFromSquared(double d2) { return d2 > 0 ? std::sqrt(d2) - 0.5 : 0.0; }

}  // namespace

std::vector<double> clearanceInCells(std::span<const std::uint8_t> blocked, int rows, int cols) {
    // A ring of blocked cells around the grid stands for the image edge.
    const int pr = rows + 2, pc = cols + 2;
    std::vector<double> grid(static_cast<std::size_t>(pr) * pc, 0.0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)] =
                blocked[static_cast<std::size_t>(r) * cols + c] ? 0.0 : kFar;
    squaredDistancesInPlace(grid, pr, pc);
    std::vector<double> clearance(static_cast<std::size_t>(rows) * cols, 0.0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            clearance[static_cast<std::size_t>(r) * cols + c] =
                clearanceFromSquared(grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)]);
    return clearance;
}

double siteScore(double clearance_m, double slope_deg, double max_residual_m, const AnalysisOptions& options) {
    return clearance_m /
           ((1.0 + slope_deg / options.max_slope_deg) * (1.0 + max_residual_m / options.max_residual_m));
}

void findLandingSites(std::span<const CellResult> cells, const AnalysisOptions& options,
                      std::vector<LandingSite>& sites) {
    sites.clear();
    const int rows = options.rows, cols = options.cols;
    auto index = [cols](int r, int c) { return static_cast<std::size_t>(r) * cols + c; };
    auto safe = [&](int r, int c) { return cells[index(r, c)].verdict == Verdict::Safe; };

    const int pr = rows + 2, pc = cols + 2;
    std::vector<double> distance2(static_cast<std::size_t>(pr) * pc, 0.0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            distance2[static_cast<std::size_t>(r + 1) * pc + (c + 1)] = safe(r, c) ? kFar : 0.0;
    squaredDistancesInPlace(distance2, pr, pc);

    struct Candidate {
        double score;
        std::uint32_t cell;
        double clearance_cells, clearance_m;
    };
    std::vector<Candidate> candidates;
    for (int r = 1; r + 1 < rows; ++r)
        for (int c = 1; c + 1 < cols; ++c) {
            bool all_safe = true;
            double ground = 0;  // mean ground size of a cell over the 3 x 3 block
            for (int dr = -1; dr <= 1 && all_safe; ++dr)
                for (int dc = -1; dc <= 1 && all_safe; ++dc) {
                    all_safe = safe(r + dr, c + dc);
                    const Eigen::Vector2d& size = cells[index(r + dr, c + dc)].size_m;
                    ground += 0.5 * (size.x() + size.y()) / 9.0;
                }
            if (!all_safe) continue;
            const CellResult& cell = cells[index(r, c)];
            const double clearance_cells = clearanceFromSquared(distance2[static_cast<std::size_t>(r + 1) * pc + (c + 1)]);
            const double clearance_m = clearance_cells * ground;
            candidates.push_back({siteScore(clearance_m, cell.slope_deg, cell.roughness_m, options),
                                  static_cast<std::uint32_t>(index(r, c)), clearance_cells, clearance_m});
        }
    // Best first; ties in row-major order, so the ranking depends on nothing else.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        if (a.score != b.score) return a.score > b.score;
        return a.cell < b.cell;
    });

    // Cells within 2 (Chebyshev) of a kept site.
    std::vector<std::uint8_t> suppressed(cells.size(), 0);
    for (const Candidate& candidate : candidates) {
        if (static_cast<int>(sites.size()) >= options.max_sites) break;
        if (suppressed[candidate.cell]) continue;
        const int r = static_cast<int>(candidate.cell) / cols, c = static_cast<int>(candidate.cell) % cols;
        for (int sr = std::max(0, r - 2); sr <= std::min(rows - 1, r + 2); ++sr)
            for (int sc = std::max(0, c - 2); sc <= std::min(cols - 1, c + 2); ++sc) suppressed[index(sr, sc)] = 1;
        LandingSite site;
        site.rank = static_cast<int>(sites.size()) + 1;
        site.row = r;
        site.col = c;
        site.centroid = cells[candidate.cell].centroid;
        site.clearance_cells = candidate.clearance_cells;
        site.clearance_m = candidate.clearance_m;
        site.score = candidate.score;
        sites.push_back(site);
    }
}

std::vector<LandingSite> findLandingSites(std::span<const CellResult> cells, const AnalysisOptions& options) {
    std::vector<LandingSite> sites;
    findLandingSites(cells, options, sites);
    return sites;
}

}  // namespace landsite
