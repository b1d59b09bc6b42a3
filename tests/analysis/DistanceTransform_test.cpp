// The distance transform against its definition, and the clear disc's radius made of it.
#include "landsite/analysis/DistanceTransform.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

// The radius of the clear disc about each cell, as the maps measure it.
std::vector<double> clearanceInCells(const std::vector<std::uint8_t>& blocked, int rows, int cols) {
    std::vector<double> d = squaredDistancesToBlocked(blocked, rows, cols, true);
    for (double& v : d) v = clearRadiusCells(v);
    return d;
}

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

TEST(DistanceTransform, OpenGridIsLimitedByTheEdge) {
    const std::vector<std::uint8_t> open(9 * 9, 0);
    const auto d = clearanceInCells(open, 9, 9);
    EXPECT_DOUBLE_EQ(d[4 * 9 + 4], 4.5);
    EXPECT_DOUBLE_EQ(d[0], 0.5);
    EXPECT_DOUBLE_EQ(d[2 * 9 + 7], 1.5);  // two cells from the right edge
}

TEST(DistanceTransform, NearestBlockedCellAlongARowAndOnADiagonal) {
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

TEST(DistanceTransform, MatchesBruteForceOnRandomGrids) {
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

// The squared distances are whole numbers, so they must be the definition's exactly, with and
// without the edge, on grids narrower and wider than the columns the pass down them takes at once
// (8), and not a multiple of them.
TEST(DistanceTransform, SquaredDistancesAreTheDefinitionsExactlyWithAndWithoutTheEdge) {
    std::mt19937 rng(11);
    for (const auto& [rows, cols] : {std::pair{9, 17}, std::pair{23, 8}, std::pair{5, 1}, std::pair{1, 5},
                                     std::pair{33, 31}, std::pair{12, 7}, std::pair{6, 40}}) {
        std::bernoulli_distribution block(0.08);
        std::vector<std::uint8_t> grid(static_cast<std::size_t>(rows) * cols);
        for (auto& g : grid) g = block(rng);
        grid[static_cast<std::size_t>(rows / 2) * cols + cols / 3] = 1;  // at least one blocked cell
        for (const bool edge : {true, false}) {
            const std::vector<double> d = squaredDistancesToBlocked(grid, rows, cols, edge);
            for (int r = 0; r < rows; ++r)
                for (int c = 0; c < cols; ++c) {
                    double best = 1e300;
                    for (int br = -1; br <= rows; ++br)
                        for (int bc = -1; bc <= cols; ++bc) {
                            const bool outside = br < 0 || bc < 0 || br >= rows || bc >= cols;
                            const bool blocked = outside ? edge : grid[static_cast<std::size_t>(br) * cols + bc] != 0;
                            if (blocked) best = std::min(best, double((br - r) * (br - r) + (bc - c) * (bc - c)));
                        }
                    ASSERT_EQ(d[static_cast<std::size_t>(r) * cols + c], best)
                        << rows << "x" << cols << " cell " << r << "," << c << (edge ? " with" : " without") << " the edge";
                }
        }
    }
}

TEST(DistanceTransform, WithoutTheEdgeAGridWithNothingBlockedIsFarEverywhere) {
    const std::vector<std::uint8_t> open(5 * 7, 0);
    for (const double d : squaredDistancesToBlocked(open, 5, 7, false)) EXPECT_GE(d, 1e12);
    std::vector<std::uint8_t> one(5 * 7, 0);
    one[2 * 7 + 3] = 1;
    const std::vector<double> d = squaredDistancesToBlocked(one, 5, 7, false);
    EXPECT_EQ(d[2 * 7 + 3], 0.0);
    EXPECT_EQ(d[0], 9.0 + 4.0) << "(0, 0) to (2, 3), the edge not counting";
    EXPECT_EQ(d[4 * 7 + 6], 4.0 + 9.0);
}

}  // namespace
}  // namespace landsite
