#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "StereoTestData.h"
#include "TexturelessWall.h"
#include "landsite/stereo/DisparityScores.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite {
namespace {

StereoOptions stockSgbm() {
    StereoOptions o;
    o.reference = ReferenceView::Left;
    o.matcher.sgbm_mode = SgbmMode::Sgbm;
    o.matcher.block_size = 5;
    o.matcher.uniqueness_ratio = 10;
    o.matcher.lr_tolerance = -1;
    o.matcher.pad_border = false;
    o.matcher.plain_texture = 0;
    return o;
}

StereoOptions ours() {
    StereoOptions o;
    o.reference = ReferenceView::Left;
    return o;
}

struct WallResult {
    DisparityScores all, wall;
};

WallResult score(const test::WallScene& s, const StereoOptions& o) {
    const StereoPipeline pipeline(s.calibration, o);
    const StereoResult r = pipeline.process(s.left, s.right, 0);
    const RectifiedGeometry g = s.calibration.geometry();
    cv::Mat wall_mask;
    s.mask.copyTo(wall_mask, s.wall);
    return {scoreDisparity(r.disparity, s.truth, s.mask, g), scoreDisparity(r.disparity, s.truth, wall_mask, g)};
}

// Measured (docs/stereo.md, "Plain walls"): Piano's wall on the left half, 30.7 % of it given
// points by stock SGBM, 7.3 % before the plain check, 3.8 % with it; Recycle's on the right half,
// where the default matcher invented more than stock SGBM (14.5 % wrong points against 13.6 %)
// and invents 2.6 % with the check.
struct WallBound {
    const char* scene;
    test::WallSide side;
    double wrong_points;   // bound on the whole image's, with the check
    double wall_coverage;  // bound on the wall's share given a point, with the check
};

class MadeWalls : public ::testing::TestWithParam<WallBound> {};

TEST_P(MadeWalls, GetFewerInventedPointsThanStockSgbm) {
    const WallBound b = GetParam();
    LANDSITE_REQUIRE_DATA(test::middlebury(b.scene));
    const test::WallScene s = test::plainWallScene(test::middlebury(b.scene), b.side);
    StereoOptions before = ours();
    before.matcher.plain_texture = 0;
    const WallResult stock = score(s, stockSgbm()), unchecked = score(s, before), checked = score(s, ours());
    EXPECT_LT(checked.all.wrong_points, b.wrong_points);
    EXPECT_LT(checked.wall.coverage, b.wall_coverage);
    EXPECT_LT(checked.all.wrong_points, stock.all.wrong_points);
    EXPECT_LT(checked.all.wrong_points, unchecked.all.wrong_points - 0.03);
    EXPECT_LT(checked.wall.coverage, 0.6 * unchecked.wall.coverage);
    // What the check removes off the wall costs little of the points that are right.
    EXPECT_GT(checked.all.depth_within_5, unchecked.all.depth_within_5 - 0.02);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MadeWalls,
                         ::testing::Values(WallBound{"Piano", test::WallSide::LeftHalf, 0.18, 0.06},
                                           WallBound{"Recycle", test::WallSide::RightHalf, 0.05, 0.14}),
                         [](const auto& info) {
                             return std::string(info.param.scene) +
                                    (info.param.side == test::WallSide::LeftHalf ? "LeftHalf" : "RightHalf");
                         });

// The table of docs/stereo.md ("Plain walls"), a measurement rather than a check, so disabled (run
// it with --gtest_also_run_disabled_tests): stock SGBM, the default matcher without the plain
// check and with it, on every scene and half; WALL_DIR=folder also
// writes each made pair (im0, im1, ground truth, mask) for `landsite stereo`; WALL_GRAIN,
// WALL_NOISE, WALL_SLANT, WALL_T and WALL_R change the wall's look and the check's settings.
TEST(TexturelessWall, DISABLED_Measure) {
    for (const char* scene : {"Adirondack", "Motorcycle", "Piano", "Recycle"})
        for (const auto side : {test::WallSide::LeftHalf, test::WallSide::RightHalf}) {
            test::WallLook look;
            if (const char* g = std::getenv("WALL_GRAIN")) look.grain = std::atof(g);
            if (const char* n = std::getenv("WALL_SLANT")) look.slant = std::atof(n);
            if (const char* n = std::getenv("WALL_NOISE")) look.noise_sigma = std::atof(n);
            const auto s = test::plainWallScene(test::middlebury(scene), side, look);
            if (const char* dir = std::getenv("WALL_DIR")) {
                const std::string stem = std::string(dir) + "/" + scene + (side == test::WallSide::LeftHalf ? "-L" : "-R");
                cv::imwrite(stem + "-im0.png", s.left);
                cv::imwrite(stem + "-im1.png", s.right);
                cv::imwrite(stem + "-mask.png", s.mask);
                std::ofstream(stem + "-gt.pfm", std::ios::binary) << formatPfm(s.truth);
            }
            StereoOptions after = ours();
            if (const char* t = std::getenv("WALL_T")) after.matcher.plain_texture = std::atof(t);
            if (const char* r = std::getenv("WALL_R")) after.matcher.plain_reach = std::atof(r);
            StereoOptions before = ours();
            before.matcher.plain_texture = 0;
            for (const auto& [name, o] : {std::pair{"stock", stockSgbm()}, std::pair{"before", before}, std::pair{"ours", after}}) {
                const WallResult w = score(s, o);
                std::printf("%-10s %s %-6s all: bad2 %5.1f within5 %5.1f wrong %5.1f cov %5.1f | wall: cov %5.1f wrong %5.1f\n",
                            scene, side == test::WallSide::LeftHalf ? "L" : "R", name, 100 * w.all.bad_2,
                            100 * w.all.depth_within_5, 100 * w.all.wrong_points, 100 * w.all.coverage,
                            100 * w.wall.coverage, 100 * w.wall.wrong_points);
            }
        }
}

}  // namespace
}  // namespace landsite
