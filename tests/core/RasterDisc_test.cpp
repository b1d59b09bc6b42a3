#include "landsite/core/RasterDisc.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

std::vector<std::pair<int, int>> pixelsInDisc(const Eigen::Vector2d& centre, double radius) {
    std::vector<std::pair<int, int>> pixels;
    forEachPixelInDisc(centre, radius, [&](int x, int y) { pixels.emplace_back(x, y); });
    return pixels;
}

TEST(RasterDisc, ARadiusOfOneOnAPixelCentreTakesItsFourNeighboursRimIncluded) {
    const std::vector<std::pair<int, int>> expected = {{5, 2}, {4, 3}, {5, 3}, {6, 3}, {5, 4}};
    EXPECT_EQ(pixelsInDisc({5, 3}, 1.0), expected);
}

TEST(RasterDisc, ARadiusOfZeroTakesOnlyAPixelItsCentreIsOn) {
    EXPECT_EQ(pixelsInDisc({2, 7}, 0.0), (std::vector<std::pair<int, int>>{{2, 7}}));
    EXPECT_TRUE(pixelsInDisc({2.5, 7}, 0.0).empty());
}

TEST(RasterDisc, PixelsOffTheRasterAreVisitedToo) {
    const std::vector<std::pair<int, int>> expected = {{0, -1}, {-1, 0}, {0, 0}, {1, 0}, {0, 1}};
    EXPECT_EQ(pixelsInDisc({0, 0}, 1.0), expected);
}

TEST(RasterDisc, BetweenPixelCentresTheCountMatchesTheDistanceTest) {
    const Eigen::Vector2d centre(10.3, -4.6);
    const double radius = 3.7;
    int expected = 0;
    for (int y = -20; y <= 20; ++y)
        for (int x = -10; x <= 30; ++x) expected += (Eigen::Vector2d(x, y) - centre).norm() <= radius;
    EXPECT_EQ(static_cast<int>(pixelsInDisc(centre, radius).size()), expected);
}

}  // namespace
}  // namespace landsite
