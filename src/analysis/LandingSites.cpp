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

}  // namespace

std::vector<double> clearanceInCells(std::span<const std::uint8_t> blocked, int rows, int cols) {
    // A ring of blocked cells around the grid stands for the image edge.
    const int pr = rows + 2, pc = cols + 2;
    std::vector<double> grid(static_cast<std::size_t>(pr) * pc, 0.0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)] =
                blocked[static_cast<std::size_t>(r) * cols + c] ? 0.0 : kFar;

    const int longest = std::max(pr, pc);
    std::vector<int> v(static_cast<std::size_t>(longest));
    std::vector<double> z(static_cast<std::size_t>(longest) + 1);
    std::vector<double> line(static_cast<std::size_t>(longest));
    for (int c = 0; c < pc; ++c) {  // down the columns
        distanceTransform1d(grid.data() + c, pr, pc, line.data(), v.data(), z.data());
        for (int r = 0; r < pr; ++r) grid[static_cast<std::size_t>(r) * pc + c] = line[static_cast<std::size_t>(r)];
    }
    for (int r = 0; r < pr; ++r) {  // then along the rows
        double* row = grid.data() + static_cast<std::size_t>(r) * pc;
        distanceTransform1d(row, pc, 1, line.data(), v.data(), z.data());
        std::copy(line.begin(), line.begin() + pc, row);
    }

    std::vector<double> clearance(static_cast<std::size_t>(rows) * cols, 0.0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double d2 = grid[static_cast<std::size_t>(r + 1) * pc + (c + 1)];
            clearance[static_cast<std::size_t>(r) * cols + c] = d2 > 0 ? std::sqrt(d2) - 0.5 : 0.0;
        }
    return clearance;
}

double siteScore(double clearance_m, double slope_deg, double max_residual_m, const AnalysisOptions& options) {
    return clearance_m /
           ((1.0 + slope_deg / options.max_slope_deg) * (1.0 + max_residual_m / options.max_residual_m));
}

std::vector<LandingSite> findLandingSites(std::span<const CellResult> cells, const AnalysisOptions& options) {
    const int rows = options.rows, cols = options.cols;
    auto index = [cols](int r, int c) { return static_cast<std::size_t>(r) * cols + c; };
    auto safe = [&](int r, int c) { return cells[index(r, c)].verdict == Verdict::Safe; };

    std::vector<std::uint8_t> blocked(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) blocked[k] = cells[k].verdict != Verdict::Safe;
    const std::vector<double> clearance = clearanceInCells(blocked, rows, cols);

    std::vector<LandingSite> candidates;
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
            LandingSite site;
            site.row = r;
            site.col = c;
            site.centroid = cell.centroid;
            site.clearance_cells = clearance[index(r, c)];
            site.clearance_m = site.clearance_cells * ground;
            site.score = siteScore(site.clearance_m, cell.slope_deg, cell.max_residual_m, options);
            candidates.push_back(site);
        }
    // Best first; ties by position so the order never depends on anything else.
    std::sort(candidates.begin(), candidates.end(), [](const LandingSite& a, const LandingSite& b) {
        if (a.score != b.score) return a.score > b.score;
        if (a.row != b.row) return a.row < b.row;
        return a.col < b.col;
    });

    std::vector<LandingSite> sites;
    for (const LandingSite& candidate : candidates) {
        if (static_cast<int>(sites.size()) >= options.max_sites) break;
        const bool near_better = std::any_of(sites.begin(), sites.end(), [&](const LandingSite& s) {
            return std::max(std::abs(s.row - candidate.row), std::abs(s.col - candidate.col)) <= 2;
        });
        if (near_better) continue;
        sites.push_back(candidate);
        sites.back().rank = static_cast<int>(sites.size());
    }
    return sites;
}

}  // namespace landsite
