// The cells' verdicts laid on the ground (rasterizeGround): the raster's extent and pixel, each
// pixel's cell and state, the view's edge, a box's cells, and the clearances on it.
#include "landsite/analysis/GroundMap.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "TestClouds.h"
#include "landsite/analysis/GridAnalysis.h"

namespace landsite {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const test::Pinhole kCam;

// Level ground 3 m below a camera looking straight down, in 12 x 16 cells of 40 x 40 pixels
// (0.234 m of ground each), and optionally a box 0.5 m tall over pixels [300, 340) x [220, 260).
GridAnalysis analyzeGround(bool with_box) {
    std::mt19937 rng(1);
    Scene scene = test::emptyScene(kCam);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0, {0, 640, 0, 480}, 1e-4, rng);
    if (with_box) {
        std::erase_if(scene.points, [](const Point& p) { return p.j >= 300 && p.j < 340 && p.i >= 220 && p.i < 260; });
        test::addPlane(scene, kCam, Vector3d(0, 0, 1), 2.5, {300, 340, 220, 260}, 1e-4, rng);
    }
    AnalysisOptions o;
    o.rows = 12;
    o.cols = 16;
    o.threads = 1;
    o.criteria = Criteria::Thesis;
    return analyzeScene(scene, o);
}

GroundMap rasterOf(const GridAnalysis& a, double finest_m = 0) {
    return rasterizeGround(a.cells, a.binning, a.ground, a.camera, finest_m);
}

TEST(GroundMap, PixelIsAThirdOfACellAndTheExtentTheViewWithACellAllRound) {
    const GridAnalysis a = analyzeGround(false);
    const GroundMap map = rasterOf(a);
    ASSERT_GT(map.width, 0);
    EXPECT_NEAR(map.resolution_m, 0.234 / 3, 0.003);
    EXPECT_EQ(map.grid_cols, 16);
    // Centroids span 15 cells across (3.51 m) and 11 down (2.57 m); a cell more each way.
    EXPECT_NEAR(map.width * map.resolution_m, 15 * 0.24 + 2 * 0.234, 2 * map.resolution_m);
    EXPECT_NEAR(map.height * map.resolution_m, 11 * 0.24 + 2 * 0.234, 2 * map.resolution_m);
    // The same raster as the analysis's own.
    EXPECT_EQ(map.width, a.map.width);
    EXPECT_EQ(map.state, a.map.state);
}

TEST(GroundMap, EachPixelTakesTheCellItIsSeenIn) {
    const GridAnalysis a = analyzeGround(false);
    const GroundMap map = rasterOf(a);
    int safe = 0, outside = 0;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const std::size_t k = map.index(x, y);
            if (map.state[k] == GroundState::Outside) {
                ++outside;
                EXPECT_EQ(map.cell[k], -1);
                continue;
            }
            // The ground point's pixel lies in the cell the raster names.
            const auto pixel = a.camera.project(a.ground.fromGround(map.centre(x, y)));
            ASSERT_TRUE(pixel);
            const int row = a.binning.cellRowOf(static_cast<int>(std::floor(pixel->x() + 0.5)));
            const int col = a.binning.cellColOf(static_cast<int>(std::floor(pixel->y() + 0.5)));
            EXPECT_EQ(map.cell[k], row * 16 + col) << x << "," << y;
            safe += map.state[k] == GroundState::Safe;
        }
    EXPECT_GT(outside, 0) << "the cell of margin beyond the view";
    EXPECT_GT(safe, map.width * map.height / 2);
    // The pixel under the camera: safe, with the view's edge 1.44 m away (240 pixels at 3 m) to a pixel.
    const std::ptrdiff_t below = map.indexAt(Vector2d::Zero());
    ASSERT_GE(below, 0);
    EXPECT_EQ(map.state[static_cast<std::size_t>(below)], GroundState::Safe);
    EXPECT_NEAR(map.clearance_m[static_cast<std::size_t>(below)], 1.44, 2 * map.resolution_m);
    EXPECT_TRUE(std::isinf(map.obstacle_distance_m[static_cast<std::size_t>(below)]));
}

TEST(GroundMap, ABoxsCellsAreUnsafeOnTheGroundAndClearanceEndsAtThem) {
    const GridAnalysis a = analyzeGround(true);
    const GroundMap map = rasterOf(a);
    ASSERT_GT(map.width, 0);
    // The box stands over the image centre, the ground below the camera.
    const std::ptrdiff_t below = map.indexAt(Vector2d::Zero());
    ASSERT_GE(below, 0);
    EXPECT_EQ(map.state[static_cast<std::size_t>(below)], GroundState::Unsafe);
    // 1 m off along u (well clear of the box's cells, 0.47 m wide): safe, and its clearance ends
    // at the box's cells, less than a metre away.
    const std::ptrdiff_t beside = map.indexAt(Vector2d(1.0, 0.0));
    ASSERT_GE(beside, 0);
    EXPECT_EQ(map.state[static_cast<std::size_t>(beside)], GroundState::Safe);
    EXPECT_LT(map.clearance_m[static_cast<std::size_t>(beside)], 1.0);
    EXPECT_GT(map.clearance_m[static_cast<std::size_t>(beside)], 0.3);
}

TEST(GroundMap, FinestPixelIsKeptAndNothingWithoutACamera) {
    const GridAnalysis a = analyzeGround(false);
    EXPECT_DOUBLE_EQ(rasterOf(a, 0.2).resolution_m, 0.2);
    EXPECT_EQ(rasterizeGround(a.cells, a.binning, a.ground, PinholeModel{}, 0).width, 0);
    GroundFrame no_frame;
    EXPECT_EQ(rasterizeGround(a.cells, a.binning, no_frame, a.camera, 0).width, 0);
}

}  // namespace
}  // namespace landsite
