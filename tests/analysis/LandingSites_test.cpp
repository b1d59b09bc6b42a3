#include "landsite/analysis/LandingSites.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

// The definition: centre-to-centre distance to the nearest blocked cell, a ring of blocked cells
// standing for the edge, less half a cell.
double bruteForceClearance(const std::vector<std::uint8_t>& blocked, int rows, int cols, int r, int c) {
    if (blocked[static_cast<std::size_t>(r) * cols + c]) return 0.0;
    double best = 1e300;
    for (int br = -1; br <= rows; ++br)
        for (int bc = -1; bc <= cols; ++bc) {
            const bool outside = br < 0 || bc < 0 || br >= rows || bc >= cols;
            if (!outside && !blocked[static_cast<std::size_t>(br) * cols + bc]) continue;
            best = std::min(best, std::hypot(br - r, bc - c));
        }
    return best - 0.5;
}

TEST(ClearanceInCells, OpenGridIsLimitedByTheEdge) {
    const std::vector<std::uint8_t> open(9 * 9, 0);
    const auto d = clearanceInCells(open, 9, 9);
    EXPECT_DOUBLE_EQ(d[4 * 9 + 4], 4.5);
    EXPECT_DOUBLE_EQ(d[0], 0.5);
    EXPECT_DOUBLE_EQ(d[2 * 9 + 7], 1.5);  // two cells from the right edge
}

TEST(ClearanceInCells, NearestBlockedCellAlongARowAndOnADiagonal) {
    std::vector<std::uint8_t> grid(9 * 9, 0);
    grid[4 * 9 + 6] = 1;
    auto d = clearanceInCells(grid, 9, 9);
    EXPECT_DOUBLE_EQ(d[4 * 9 + 4], 1.5);
    EXPECT_DOUBLE_EQ(d[4 * 9 + 6], 0.0);
    EXPECT_DOUBLE_EQ(d[4 * 9 + 5], 0.5);
    grid[4 * 9 + 6] = 0;
    grid[2 * 9 + 2] = 1;
    d = clearanceInCells(grid, 9, 9);
    EXPECT_NEAR(d[4 * 9 + 4], std::sqrt(8.0) - 0.5, 1e-12);
}

TEST(ClearanceInCells, MatchesBruteForceOnRandomGrids) {
    std::mt19937 rng(3);
    for (const auto& [rows, cols, density] : {std::tuple{30, 30, 0.05}, std::tuple{17, 41, 0.2}, std::tuple{1, 12, 0.1},
                                             std::tuple{25, 3, 0.0}, std::tuple{40, 40, 0.01}}) {
        std::bernoulli_distribution block(density);
        std::vector<std::uint8_t> grid(static_cast<std::size_t>(rows) * cols);
        for (auto& g : grid) g = block(rng);
        const auto d = clearanceInCells(grid, rows, cols);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                ASSERT_NEAR(d[static_cast<std::size_t>(r) * cols + c], bruteForceClearance(grid, rows, cols, r, c), 1e-9)
                    << rows << "x" << cols << " cell " << r << "," << c;
    }
}

// A rows x cols grid of safe, level cells 0.2 m x 0.1 m on the ground (mean size 0.15 m).
std::vector<CellResult> levelGrid(int rows, int cols) {
    std::vector<CellResult> cells(static_cast<std::size_t>(rows) * cols);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            CellResult& cell = cells[static_cast<std::size_t>(r) * cols + c];
            cell.row = r;
            cell.col = c;
            cell.verdict = Verdict::Safe;
            cell.has_plane = true;
            cell.points = 100;
            cell.size_m = Eigen::Vector2d(0.2, 0.1);
            cell.centroid = Eigen::Vector3d(0.15 * c, 0.15 * r, 3.0);
            cell.roughness_m = 0.005;
        }
    return cells;
}

AnalysisOptions gridOptions(int rows, int cols) {
    AnalysisOptions o;
    o.rows = rows;
    o.cols = cols;
    o.max_sites = 100;
    return o;
}

void expectWellFormed(const std::vector<LandingSite>& sites, const std::vector<CellResult>& cells,
                      const AnalysisOptions& o) {
    for (std::size_t k = 0; k < sites.size(); ++k) {
        const LandingSite& s = sites[k];
        EXPECT_EQ(s.rank, static_cast<int>(k) + 1);
        if (k > 0) {
            EXPECT_LE(s.score, sites[k - 1].score);
        }
        EXPECT_GE(s.clearance_cells, 1.5);
        ASSERT_TRUE(s.row >= 1 && s.col >= 1 && s.row + 1 < o.rows && s.col + 1 < o.cols);
        for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc)
                EXPECT_EQ(cells[static_cast<std::size_t>(s.row + dr) * o.cols + s.col + dc].verdict, Verdict::Safe);
        for (std::size_t m = 0; m < k; ++m)
            EXPECT_GT(std::max(std::abs(sites[m].row - s.row), std::abs(sites[m].col - s.col)), 2)
                << "sites " << m << " and " << k << " are the same place";
    }
}

TEST(LandingSites, OpenGroundRanksTheMiddleFirst) {
    const AnalysisOptions o = gridOptions(11, 11);
    const auto cells = levelGrid(11, 11);
    const auto sites = findLandingSites(cells, o);
    ASSERT_FALSE(sites.empty());
    EXPECT_EQ(sites[0].row, 5);
    EXPECT_EQ(sites[0].col, 5);
    EXPECT_DOUBLE_EQ(sites[0].clearance_cells, 5.5);
    EXPECT_NEAR(sites[0].clearance_m, 5.5 * 0.15, 1e-12);
    EXPECT_NEAR(sites[0].score, siteScore(5.5 * 0.15, 0.0, 0.005, o), 1e-12);
    EXPECT_EQ(sites[0].centroid, cells[5 * 11 + 5].centroid);
    expectWellFormed(sites, cells, o);
    // The suppression keeps sites apart, and each dropped candidate is near a better site.
    for (int r = 1; r < 10; ++r)
        for (int c = 1; c < 10; ++c) {
            const bool near = std::any_of(sites.begin(), sites.end(), [&](const LandingSite& s) {
                return std::max(std::abs(s.row - r), std::abs(s.col - c)) <= 2;
            });
            EXPECT_TRUE(near) << "candidate " << r << "," << c << " neither kept nor suppressed";
        }
}

TEST(LandingSites, KeepsAtMostMaxSites) {
    AnalysisOptions o = gridOptions(30, 30);
    const auto cells = levelGrid(30, 30);
    EXPECT_GT(findLandingSites(cells, o).size(), 3u);
    o.max_sites = 3;
    EXPECT_EQ(findLandingSites(cells, o).size(), 3u);
    o.max_sites = 0;
    EXPECT_TRUE(findLandingSites(cells, o).empty());
}

TEST(LandingSites, UnsafeAndUnknownCellsBlock) {
    const AnalysisOptions o = gridOptions(12, 12);
    auto cells = levelGrid(12, 12);
    cells[6 * 12 + 6].verdict = Verdict::Unsafe;
    cells[3 * 12 + 2].verdict = Verdict::Unknown;
    const auto sites = findLandingSites(cells, o);
    expectWellFormed(sites, cells, o);
    for (const LandingSite& s : sites) {
        const double to_unsafe = std::hypot(s.row - 6, s.col - 6) - 0.5;
        const double to_unknown = std::hypot(s.row - 3, s.col - 2) - 0.5;
        EXPECT_LE(s.clearance_cells, std::min(to_unsafe, to_unknown) + 1e-12);
    }
}

TEST(LandingSites, OnlyAllSafeBlocksQualify) {
    // A 3-wide strip of safe cells: only its middle row can be sites, one every 3 cells.
    const AnalysisOptions o = gridOptions(7, 20);
    auto cells = levelGrid(7, 20);
    for (CellResult& cell : cells)
        if (cell.row < 2 || cell.row > 4) cell.verdict = Verdict::Unsafe;
    const auto sites = findLandingSites(cells, o);
    ASSERT_FALSE(sites.empty());
    expectWellFormed(sites, cells, o);
    for (const LandingSite& s : sites) {
        EXPECT_EQ(s.row, 3);
        EXPECT_DOUBLE_EQ(s.clearance_cells, 1.5);
    }
    EXPECT_EQ(sites.size(), 6u);  // columns 1..18, one per 3: 1, 4, 7, 10, 13, 16
}

TEST(LandingSites, FlatterAndSmootherRankHigher) {
    // Two identical open areas either side of an unsafe wall; the right one is steeper.
    const AnalysisOptions o = gridOptions(9, 19);
    auto cells = levelGrid(9, 19);
    for (CellResult& cell : cells) {
        if (cell.col == 9) cell.verdict = Verdict::Unsafe;
        if (cell.col > 9) cell.slope_deg = 10.0;
    }
    auto sites = findLandingSites(cells, o);
    ASSERT_GE(sites.size(), 2u);
    EXPECT_LT(sites[0].col, 9);
    EXPECT_GT(sites[1].col, 9);
    EXPECT_DOUBLE_EQ(sites[0].clearance_m, sites[1].clearance_m);
    EXPECT_GT(sites[0].score, sites[1].score);

    // Roughness the same way.
    for (CellResult& cell : cells)
        if (cell.col > 9) {
            cell.slope_deg = 0.0;
            cell.roughness_m = 0.0;
        }
    sites = findLandingSites(cells, o);
    ASSERT_GE(sites.size(), 2u);
    EXPECT_GT(sites[0].col, 9);
}

TEST(LandingSites, ScoreFormula) {
    AnalysisOptions o;
    o.max_slope_deg = 20;
    o.max_residual_m = 0.04;
    EXPECT_DOUBLE_EQ(siteScore(2.0, 0.0, 0.0, o), 2.0);
    EXPECT_DOUBLE_EQ(siteScore(2.0, 20.0, 0.04, o), 0.5);
    EXPECT_DOUBLE_EQ(siteScore(2.0, 10.0, 0.0, o), 2.0 / 1.5);
    EXPECT_GT(siteScore(3.0, 5.0, 0.01, o), siteScore(2.0, 5.0, 0.01, o));
}

}  // namespace
}  // namespace landsite
