// The elevation map: its noise model, its extent, its gaps, and columns that hold more than the
// ground (an overhang), on clouds made here with known geometry and noise.
#include "landsite/analysis/ElevationMap.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "TestClouds.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/analysis/GridAnalysis.h"

namespace landsite {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const test::Pinhole kCam;
constexpr test::PixelRect kWholeImage{0, 640, 0, 480};

// The camera 3 m above level ground, looking straight down: up is -z, u and v are x and y.
GroundFrame levelFrame(double height = 3.0) {
    GroundFrame f;
    f.valid = true;
    f.up = Vector3d(0, 0, -1);
    f.offset = -height;
    f.origin = Vector3d(0, 0, height);
    f.axis_u = Vector3d(1, 0, 0);
    f.axis_v = f.axis_u.cross(f.up);
    f.camera_height_m = height;
    return f;
}

Scene flatScene(double sigma_w, unsigned seed) {
    std::mt19937 rng(seed);
    Scene scene = test::emptyScene(kCam);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0, kWholeImage, sigma_w, rng);
    return scene;
}

TEST(ElevationMap, DepthNoiseComesFromTheDisparitiesInEitherUnit) {
    // The test clouds give d in whole pixels (f B = 500 x 0.12 = 60 px m).
    Scene scene = flatScene(0.0, 1);
    const PinholeModel camera = estimatePinhole(scene);
    DepthNoise noise = estimateDepthNoise(scene, 0.15, 0, camera);
    EXPECT_TRUE(noise.from_data);
    EXPECT_NEAR(noise.focal_baseline_pxm, 60.0, 0.6);
    EXPECT_NEAR(noise.sigmaAt(3.0), 9 * 0.15 / 60.0, 1e-3);
    // The same in Triclops' 1/256 pixel.
    for (Point& p : scene.points) p.d *= 256;
    noise = estimateDepthNoise(scene, 0.15, 0, camera);
    EXPECT_TRUE(noise.from_data);
    EXPECT_NEAR(noise.focal_baseline_pxm, 60.0, 0.6);
    // No disparities: the option, else the thesis's camera, said to be assumed.
    for (Point& p : scene.points) p.d = 0;
    noise = estimateDepthNoise(scene, 0.15, 80.0, camera);
    EXPECT_FALSE(noise.from_data);
    EXPECT_FALSE(noise.assumed);
    EXPECT_DOUBLE_EQ(noise.focal_baseline_pxm, 80.0);
    noise = estimateDepthNoise(scene, 0.15, 0, camera);
    EXPECT_TRUE(noise.assumed);
    EXPECT_FALSE(noise.disparities_disagree);
    EXPECT_DOUBLE_EQ(noise.focal_baseline_pxm, kAssumedFocalBaselinePxm);
    // Disparities whose z d do not agree (every other point's half again, as a disparity stored
    // without an offset of the principal points would vary): no f B from them, and said so.
    Scene disagreeing = flatScene(0.0, 1);
    for (std::size_t k = 0; k < disagreeing.points.size(); k += 2) disagreeing.points[k].d = disagreeing.points[k].d * 3 / 2;
    noise = estimateDepthNoise(disagreeing, 0.15, 0, camera);
    EXPECT_FALSE(noise.from_data);
    EXPECT_TRUE(noise.assumed);
    EXPECT_TRUE(noise.disparities_disagree);
}

TEST(ElevationMap, MeansAndTheirSigmasFollowThePointsNoise) {
    // sigma on 1/z of 2e-4 is a disparity sigma of 0.012 px at f B = 60: a point's depth sigma of
    // 9 x 2e-4 = 1.8 mm at 3 m.
    const Scene scene = flatScene(2e-4, 2);
    DepthNoise noise;
    noise.focal_baseline_pxm = 60.0;
    noise.disparity_sigma_px = 60.0 * 2e-4;
    ElevationMapOptions options;
    options.resolution_m = 0.05;
    const ElevationMap map = buildElevationMap(scene, levelFrame(), noise, options, estimatePinhole(scene));
    ASSERT_GT(map.width, 0);
    // The view is 3.84 x 2.88 m; the map spans it and no more than a few cells besides (two each
    // way, and one to put the cells on the lattice).
    EXPECT_NEAR(map.width * map.resolution_m, 3.84, 0.35);
    EXPECT_NEAR(map.height * map.resolution_m, 2.88, 0.35);
    EXPECT_NEAR(std::remainder(map.origin.x(), map.resolution_m), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(map.origin.y(), map.resolution_m), 0.0, 1e-9);
    EXPECT_EQ(map.points_used, scene.points.size());
    double z2 = 0;
    int cells = 0;
    for (std::size_t k = 0; k < map.size(); ++k) {
        if (map.count[k] < 20 || !map.in_view[k]) continue;
        ++cells;
        EXPECT_NEAR(map.point_sigma_m[k], 0.0018, 2e-4);
        EXPECT_NEAR(map.mean_sigma_m[k], map.point_sigma_m[k] / std::sqrt(double(map.count[k])), 3e-4);
        const double z = map.mean_m[k] / map.mean_sigma_m[k];
        z2 += z * z;
        EXPECT_LE(map.min_m[k], map.mean_m[k]);
        EXPECT_LE(map.second_m[k], map.max_m[k]);
        EXPECT_GE(map.second_m[k], map.mean_m[k] - 0.01);
    }
    ASSERT_GT(cells, 3000);
    // The means scatter as their sigmas say: a chi-square per cell near 1.
    EXPECT_NEAR(z2 / cells, 1.0, 0.15);
}

TEST(ElevationMap, AWildPointStretchesNothing) {
    Scene scene = flatScene(1e-4, 3);
    DepthNoise noise;
    noise.focal_baseline_pxm = 60.0;
    ElevationMapOptions options;
    options.resolution_m = 0.05;
    const ElevationMap before = buildElevationMap(scene, levelFrame(), noise, options);
    Point wild = scene.points[1000];
    wild.x = 1e6f;
    scene.points.push_back(wild);
    const ElevationMap after = buildElevationMap(scene, levelFrame(), noise, options);
    EXPECT_EQ(after.width, before.width);
    EXPECT_EQ(after.height, before.height);
    EXPECT_TRUE(after.origin.isApprox(before.origin));
    EXPECT_EQ(after.points_dropped, before.points_dropped + 1);
}

TEST(ElevationMap, OneCellGapsAreFilledWiderOnesStayUnknown) {
    // A small view (under the 8192 points the extent is sampled from, so that removing points
    // inside it moves nothing): 100 x 80 pixels, 0.6 x 0.48 m at 3 m.
    test::Pinhole cam;
    cam.width = 100;
    cam.height = 80;
    cam.cx = 50;
    cam.cy = 40;
    std::mt19937 rng(4);
    Scene scene = test::emptyScene(cam);
    test::addPlane(scene, cam, Vector3d(0, 0, 1), 3.0, {0, 100, 0, 80}, 0.0, rng);
    DepthNoise noise;
    noise.focal_baseline_pxm = 60.0;
    ElevationMapOptions options;
    options.resolution_m = 0.05;
    const GroundFrame frame = levelFrame();
    const ElevationMap full = buildElevationMap(scene, frame, noise, options);
    // Empty one column of cells over three rows, and a 2 x 2 block of cells.
    const int cx = full.width / 2, cy = full.height / 2;
    auto cellOf = [&](const Point& p) {
        const std::ptrdiff_t k = full.indexAt(frame.toGround(Vector3d(p.x, p.y, p.z)));
        return Eigen::Vector2i(static_cast<int>(k % full.width), static_cast<int>(k / full.width));
    };
    std::erase_if(scene.points, [&](const Point& p) {
        const Eigen::Vector2i c = cellOf(p);
        const bool strip = c.x() == cx - 3 && std::abs(c.y() - cy) <= 1;
        const bool block = (c.x() == cx + 2 || c.x() == cx + 3) && (c.y() == cy || c.y() == cy + 1);
        return strip || block;
    });
    const ElevationMap map = buildElevationMap(scene, frame, noise, options);
    ASSERT_EQ(map.width, full.width);
    ASSERT_TRUE(map.origin.isApprox(full.origin));
    const std::size_t in_strip = map.index(cx - 3, cy), in_block = map.index(cx + 2, cy);
    EXPECT_EQ(map.count[in_strip], 0u);
    EXPECT_TRUE(map.filled[in_strip]);
    EXPECT_TRUE(map.known(in_strip));
    EXPECT_NEAR(map.mean_m[in_strip], 0.0, 1e-3);
    EXPECT_GT(map.mean_sigma_m[in_strip], map.mean_sigma_m[map.index(cx - 4, cy)]);
    EXPECT_FALSE(map.known(in_block));
    EXPECT_FALSE(map.known(map.index(cx + 3, cy + 1)));
}

TEST(ElevationMap, AnOverhangObstructsTheColumnsUnderIt) {
    // Ground 3 m below, and a table top 0.7 m over it whose points share the ground's columns: as
    // a camera sees a table from the side, floor under it and top above it.
    Scene scene = flatScene(1e-4, 5);
    for (int i = 200; i < 280; ++i)
        for (int j = 300; j < 380; ++j) {
            Point p = test::planePoint(kCam, Vector3d(0, 0, 1), 2.3, i, j, 0.0);
            scene.points.push_back(p);
        }
    DepthNoise noise;
    noise.focal_baseline_pxm = 60.0;
    ElevationMapOptions options;
    options.resolution_m = 0.0625;
    const ElevationMap map = buildElevationMap(scene, levelFrame(), noise, options);
    // The table's points (x, y) = (u, v) at z = 2.3: pixel (240, 340) is at (0.092, 0) m.
    const std::ptrdiff_t under = map.indexAt(Vector2d(0.092, 0.0));
    ASSERT_GE(under, 0);
    const std::size_t k = static_cast<std::size_t>(under);
    EXPECT_NEAR(map.max_m[k], 0.7, 0.01);
    EXPECT_NEAR(map.min_m[k], 0.0, 0.01);
    AnalysisOptions o;
    o.check();
    const FootprintMap f = evaluateFootprints(map, o);
    EXPECT_TRUE(f.reasons[k] & kMapObstruction);
    EXPECT_FLOAT_EQ(f.obstacle_distance_m[k], 0.0f);
}

TEST(ElevationMap, AnalysisGivesSitesOnFlatGroundAndNoneUnderATable) {
    Scene scene = flatScene(1e-4, 6);
    AnalysisOptions o;
    o.vehicle_radius_m = 0.4;
    o.margin_m = 0.1;
    const GridAnalysis open = analyzeScene(scene, o);
    ASSERT_FALSE(open.sites.empty());
    EXPECT_LT(open.sites.front().ground.norm(), 0.2);  // below the camera: the best place
    EXPECT_GE(open.sites.front().p_safe, o.confidence);
    EXPECT_GT(open.ground_support, 0.95);
    // A table top 0.7 m over the middle of the view, seen with the floor under it.
    for (int i = 140; i < 340; ++i)
        for (int j = 220; j < 420; ++j) scene.points.push_back(test::planePoint(kCam, Vector3d(0, 0, 1), 2.3, i, j, 0.0));
    const GridAnalysis tabled = analyzeScene(scene, o);
    // The top spans (-0.46..0.46, -0.46..0.46) m at 2.3 m, over the ground's (u, v).
    for (const LandingSite& s : tabled.sites) {
        const double beyond = std::max(std::abs(s.ground.x()), std::abs(s.ground.y())) - 0.46;
        EXPECT_GT(beyond, o.vehicle_radius_m + o.margin_m - 0.07) << s.ground.transpose();
    }
}

// The map's pass over the points and its in-view test do GroundFrame's and PinholeModel's
// arithmetic on copies of their numbers, for speed: every point must land in the cell indexAt
// gives for its ground point, and every cell's in_view must be what projecting its corners gives.
// A tilted view, so that no axis of the frame is an axis of the camera, with points the map must
// leave out (not finite, behind the camera, above it).
TEST(ElevationMap, ThePassOverThePointsAgreesWithTheFrameAndTheCamera) {
    std::mt19937 rng(12);
    Scene scene = test::emptyScene(kCam);
    test::addPlane(scene, kCam, test::tiltedNormal(Vector3d(0, 0, 1), 20.0, 35.0), 3.0, kWholeImage, 2e-4, rng);
    Point bad;
    bad.x = std::numeric_limits<float>::quiet_NaN();
    scene.points.insert(scene.points.begin() + 100, bad);
    bad.x = 0.1f;
    bad.z = -1.0f;
    scene.points.insert(scene.points.begin() + 200, bad);
    AnalysisOptions o;
    o.up = test::tiltedNormal(Vector3d(0, 0, 1), 20.0, 35.0);  // the ground is level: its normal is the vertical
    const GridAnalysis a = analyzeScene(scene, o);
    ASSERT_TRUE(a.ground.valid);
    const ElevationMap& m = a.elevation;
    ASSERT_GT(m.size(), 0u);
    ASSERT_EQ(m.point_cell.size(), scene.points.size());
    std::size_t used = 0;
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const Point& p = scene.points[k];
        const bool usable = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.z > 0;
        const Vector3d x(p.x, p.y, p.z);
        const std::ptrdiff_t cell = usable ? m.indexAt(a.ground.toGround(x)) : -1;
        ASSERT_EQ(m.point_cell[k], cell) << "point " << k;
        used += cell >= 0 && a.ground.heightOf(x) <= a.ground.camera_height_m;
    }
    EXPECT_EQ(m.points_used, used);
    EXPECT_GT(used, scene.points.size() * 9 / 10);
    int inside = 0;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const std::size_t k = m.index(x, y);
            const double h = m.known(k) ? m.mean_m[k] : 0.0, half = 0.5 * m.resolution_m;
            bool seen = true;
            for (const Vector2d& d : {Vector2d(-half, -half), Vector2d(half, -half), Vector2d(half, half), Vector2d(-half, half)}) {
                const auto pixel = a.camera.project(a.ground.fromGround(m.centre(x, y) + d, h));
                seen = seen && pixel && pixel->x() >= -0.5 && pixel->y() >= -0.5 && pixel->x() <= kCam.height - 0.5 &&
                       pixel->y() <= kCam.width - 0.5;
            }
            ASSERT_EQ(m.in_view[k] != 0, seen) << "cell " << x << ", " << y;
            inside += seen;
        }
    EXPECT_GT(inside, 100);
    EXPECT_LT(inside, static_cast<int>(m.size()));  // the view's edge cuts the map
}

}  // namespace
}  // namespace landsite
