#include "landsite/analysis/GridBinning.h"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

// Points at random pixels, some of them outside the image.
Scene randomCloud(int width, int height, int count, unsigned seed) {
    Scene scene;
    scene.image = Image(width, height);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> col(-3, width + 2), row(-3, height + 2);
    for (int k = 0; k < count; ++k) {
        Point p;
        p.i = row(rng);
        p.j = col(rng);
        p.z = static_cast<float>(k);
        scene.points.push_back(p);
    }
    return scene;
}

// The definition, point by point: j in [c W / C, (c + 1) W / C) in exact rational arithmetic.
std::vector<std::uint32_t> bruteForceCell(const Scene& scene, int rows, int cols, int r, int c) {
    const long long w = scene.width(), h = scene.height();
    std::vector<std::uint32_t> members;
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const long long i = scene.points[k].i, j = scene.points[k].j;
        if (i < 0 || j < 0 || i >= h || j >= w) continue;
        if (c * w <= j * cols && j * cols < (c + 1) * w && r * h <= i * rows && i * rows < (r + 1) * h)
            members.push_back(static_cast<std::uint32_t>(k));
    }
    return members;
}

class GridBinningSizes : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(GridBinningSizes, MatchesTheBruteForceReference) {
    const auto [rows, cols] = GetParam();
    const Scene scene = randomCloud(64, 48, 5000, 17u + rows * 31u + cols);
    const GridBinning binning(scene, rows, cols);
    ASSERT_EQ(binning.rows(), rows);
    ASSERT_EQ(binning.cols(), cols);
    std::size_t total = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const auto cell = binning.cell(r, c);
            const std::vector<std::uint32_t> got(cell.begin(), cell.end());
            EXPECT_EQ(got, bruteForceCell(scene, rows, cols, r, c)) << "cell " << r << "," << c;
            total += got.size();
        }
    std::size_t inside = 0;
    for (const Point& p : scene.points) inside += p.i >= 0 && p.j >= 0 && p.i < 48 && p.j < 64;
    EXPECT_EQ(total, inside);
    EXPECT_LT(inside, scene.points.size());  // the cloud did have outside points to ignore
}

// 1x1, dividing grids, grids that divide neither side, and grids with more cells than pixels.
INSTANTIATE_TEST_SUITE_P(Sizes, GridBinningSizes,
                         ::testing::Values(std::pair{1, 1}, std::pair{4, 8}, std::pair{6, 16}, std::pair{5, 7},
                                           std::pair{13, 30}, std::pair{30, 30}, std::pair{48, 64},
                                           std::pair{100, 90}));

TEST(GridBinning, PixelBoundsPartitionTheImageAndHoldTheirPoints) {
    const Scene scene = randomCloud(640, 480, 20000, 5u);
    const int rows = 7, cols = 11;
    const GridBinning binning(scene, rows, cols);
    int x = 0;
    for (int c = 0; c < cols; ++c) {
        const auto b = binning.pixelBounds(0, c);
        EXPECT_EQ(b.x0, x);
        EXPECT_GT(b.x1, b.x0);
        x = b.x1;
    }
    EXPECT_EQ(x, 640);
    int y = 0;
    for (int r = 0; r < rows; ++r) {
        const auto b = binning.pixelBounds(r, 0);
        EXPECT_EQ(b.y0, y);
        y = b.y1;
    }
    EXPECT_EQ(y, 480);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const auto b = binning.pixelBounds(r, c);
            for (const std::uint32_t k : binning.cell(r, c)) {
                const Point& p = scene.points[k];
                EXPECT_TRUE(p.j >= b.x0 && p.j < b.x1 && p.i >= b.y0 && p.i < b.y1);
            }
        }
    // 640 / 11 = 58.18...: column 58 is the first pixel of cell 1.
    EXPECT_EQ(binning.pixelBounds(0, 1).x0, 59);
    EXPECT_EQ(binning.pixelBounds(0, 0).x1, 59);
}

TEST(GridBinning, ThreadsGiveTheSameCells) {
    const Scene scene = randomCloud(640, 480, 60000, 9u);
    for (const auto& [rows, cols] : {std::pair{30, 30}, std::pair{7, 13}, std::pair{480, 640}}) {
        const GridBinning one(scene, rows, cols, 1);
        for (const int threads : {2, 3}) {
            const GridBinning many(scene, rows, cols, threads);
            for (int r = 0; r < rows; ++r)
                for (int c = 0; c < cols; ++c) {
                    const auto a = one.cell(r, c), b = many.cell(r, c);
                    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()))
                        << threads << " threads, cell " << r << "," << c;
                }
        }
    }
    const GridBinning three(scene, 5, 7, 3);
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 7; ++c) {
            const auto cell = three.cell(r, c);
            EXPECT_EQ(std::vector<std::uint32_t>(cell.begin(), cell.end()), bruteForceCell(scene, 5, 7, r, c));
        }
}

TEST(GridBinning, EachPointKnowsItsCell) {
    const Scene scene = randomCloud(64, 48, 3000, 11u);
    const GridBinning binning(scene, 5, 7);
    std::vector<int> seen(scene.points.size(), -1);
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 7; ++c)
            for (const std::uint32_t k : binning.cell(r, c)) seen[k] = r * 7 + c;
    for (std::size_t k = 0; k < scene.points.size(); ++k) EXPECT_EQ(binning.cellIndexOf(k), seen[k]) << k;
}

TEST(GridBinning, AssignReusesAndStartsAfresh) {
    const Scene big = randomCloud(640, 480, 30000, 12u), small = randomCloud(64, 48, 2000, 13u);
    GridBinning binning(big, 30, 30, 2);
    binning.assign(small, 6, 9);
    const GridBinning fresh(small, 6, 9);
    ASSERT_EQ(binning.rows(), 6);
    ASSERT_EQ(binning.cols(), 9);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 9; ++c) {
            const auto a = binning.cell(r, c), b = fresh.cell(r, c);
            EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
            EXPECT_EQ(binning.pixelBounds(r, c).x1, fresh.pixelBounds(r, c).x1);
        }
    for (std::size_t k = 0; k < small.points.size(); ++k) EXPECT_EQ(binning.cellIndexOf(k), fresh.cellIndexOf(k));
}

TEST(GridBinning, NoImageMeansNoPoints) {
    Scene scene;
    Point p;
    p.i = 1;
    p.j = 1;
    scene.points.assign(10, p);
    const GridBinning binning(scene, 3, 3);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(binning.cellSize(r, c), 0u);
    EXPECT_EQ(binning.cellIndexOf(4), -1);
}

}  // namespace
}  // namespace landsite
