#include "landsite/stereo/StereoPipeline.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "StereoTestData.h"
#include "landsite/core/Error.h"
#include "landsite/stereo/DisparityScores.h"
#include "landsite/stereo/ImageFile.h"
#include "landsite/stereo/Pfm.h"

namespace landsite {
namespace {

using test::MiddleburyScene;

MiddleburyScene loadMiddlebury(const std::string& scene) { return test::loadMiddlebury(test::middlebury(scene)); }

// Bounds measured with the default matcher (docs/accuracy.md, "Stereo against Middlebury ground
// truth": Adirondack bad-2 10.9%, bad-1 13.7%, within-5% 90.2%; Motorcycle 7.8%, 9.9%, 92.8%) with
// a margin of about two points for OpenCV builds that round differently. Stock SGBM scores
// 17.6% / 22.6% / 84.1% on Adirondack and 13.3% / 15.5% / 87.6% on Motorcycle, so these bounds
// fail if the tuning (padding, HH paths, block 3, left-right check) is lost.
struct Bound {
    const char* scene;
    double bad_2, bad_1, within_5;
};

class MiddleburyBounds : public ::testing::TestWithParam<Bound> {};

TEST_P(MiddleburyBounds, LeftReferenceAgainstGroundTruth) {
    const Bound b = GetParam();
    LANDSITE_REQUIRE_DATA(test::middlebury(b.scene));
    const MiddleburyScene m = loadMiddlebury(b.scene);
    StereoOptions options;
    options.reference = ReferenceView::Left;  // disp0GT is the left view's
    const StereoPipeline pipeline(m.calibration, options);
    EXPECT_EQ(pipeline.options().matcher.num_disparities, 80);  // ndisp 73 (65) rounded up
    const StereoResult r = pipeline.process(m.left, m.right, 0);
    const DisparityScores s = scoreDisparity(r.disparity, m.truth, m.mask, m.calibration.geometry());
    EXPECT_LT(s.bad_2, b.bad_2);
    EXPECT_LT(s.bad_1, b.bad_1);
    EXPECT_GT(s.depth_within_5, b.within_5);
    // Every point is within the 5 m limit and is where its disparity says.
    const RectifiedGeometry g = m.calibration.geometry();
    for (std::size_t k = 0; k < r.scene.points.size(); k += 997) {
        const Point& p = r.scene.points[k];
        ASSERT_LE(p.z, 5.0f);
        EXPECT_NEAR(p.z, g.depth(r.disparity.at<float>(p.i, p.j)), 1e-4);
        EXPECT_NEAR(p.x, (p.j - g.cx_left) * p.z / g.f, 1e-4);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, MiddleburyBounds,
                         ::testing::Values(Bound{"Adirondack", 0.13, 0.16, 0.88}, Bound{"Motorcycle", 0.10, 0.12, 0.90}),
                         [](const auto& info) { return std::string(info.param.scene); });

TEST(StereoPipeline, RightReferenceIndexesTheRightImage) {
    LANDSITE_REQUIRE_DATA(test::middlebury("Adirondack"));
    const MiddleburyScene m = loadMiddlebury("Adirondack");
    const StereoPipeline pipeline(m.calibration, StereoOptions{});  // right reference by default
    const StereoResult r = pipeline.process(m.left, m.right, 0);
    // The truth seen from the right: left pixel (i, j) with disparity t is right pixel (i, j - t).
    int checked = 0, bad = 0;
    for (int i = 0; i < m.truth.rows; ++i)
        for (int j = 0; j < m.truth.cols; ++j) {
            const float t = m.truth.at<float>(i, j);
            if (m.mask.at<std::uint8_t>(i, j) != 255 || !std::isfinite(t)) continue;
            const int jr = static_cast<int>(std::lround(j - t));
            if (jr < 0) continue;
            ++checked;
            const float d = r.disparity.at<float>(i, jr);
            bad += !(std::abs(d - t) <= 2.0f);
        }
    ASSERT_GT(checked, 200000);
    // Measured 10.7 % (the left reference: 10.9 %); a map indexed by the wrong view would be off by
    // the disparity itself almost everywhere.
    EXPECT_LT(double(bad) / checked, 0.13);
    // Each point's colour is its right-image pixel's.
    ASSERT_FALSE(r.scene.points.empty());
    const Point& p = r.scene.points[r.scene.points.size() / 2];
    const cv::Vec3b bgr = m.right.at<cv::Vec3b>(p.i, p.j);
    EXPECT_EQ(p.r, bgr[2]);
    EXPECT_EQ(p.b, bgr[0]);
    EXPECT_NEAR(p.x, (p.j - m.calibration.geometry().cx_right) * p.z / m.calibration.geometry().f, 1e-4);
}

TEST(StereoPipeline, DepthLimitIsApplied) {
    LANDSITE_REQUIRE_DATA(test::middlebury("Piano"));
    const MiddleburyScene m = loadMiddlebury("Piano");
    StereoOptions options;
    options.max_depth = 2.5;
    options.matcher.kind = MatcherKind::Bm;
    const StereoResult r = StereoPipeline(m.calibration, options).process(m.left, m.right, 0);
    ASSERT_GT(r.scene.points.size(), 10000u);
    float deepest = 0;
    for (const Point& p : r.scene.points) deepest = std::max(deepest, p.z);
    EXPECT_LE(deepest, 2.5f);
    EXPECT_GT(deepest, 2.0f);  // the limit cut into the scene rather than missing it
}

// Renders what a raw (distorted, unrectified) camera sees of a textured plane z = depth in camera
// 1's frame. `R`, `T` take camera-1 coordinates to this camera's.
cv::Mat renderPlane(const cv::Mat& texture, double metres_per_texel, double depth, const cv::Mat& K, const cv::Mat& D,
                    const cv::Mat& R, const cv::Mat& T, cv::Size size) {
    std::vector<cv::Point2f> pixels;
    for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c) pixels.emplace_back(static_cast<float>(c), static_cast<float>(r));
    std::vector<cv::Point2f> normalised;
    cv::undistortPoints(pixels, normalised, K, D);
    const cv::Matx33d Rt = cv::Matx33d(R).t();
    const cv::Vec3d centre = -(Rt * cv::Vec3d(T));
    cv::Mat map_x(size, CV_32F), map_y(size, CV_32F);
    for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c) {
            const cv::Point2f n = normalised[static_cast<std::size_t>(r) * size.width + c];
            const cv::Vec3d dir = Rt * cv::Vec3d(n.x, n.y, 1.0);
            const double t = (depth - centre[2]) / dir[2];
            map_x.at<float>(r, c) = static_cast<float>((centre[0] + t * dir[0]) / metres_per_texel + texture.cols / 2.0);
            map_y.at<float>(r, c) = static_cast<float>((centre[1] + t * dir[1]) / metres_per_texel + texture.rows / 2.0);
        }
    cv::Mat image;
    cv::remap(texture, image, map_x, map_y, cv::INTER_LINEAR);
    return image;
}

TEST(StereoPipeline, RawCalibratedPairGivesThePlaneAtItsDepth) {
    StereoCalibration c;
    c.source = "synthetic.yml";
    c.M1 = (cv::Mat_<double>(3, 3) << 400, 0, 160, 0, 400, 120, 0, 0, 1);
    c.M2 = (cv::Mat_<double>(3, 3) << 405, 0, 158, 0, 405, 122, 0, 0, 1);
    c.D1 = (cv::Mat_<double>(1, 5) << -0.12, 0.03, 0, 0, 0);
    c.D2 = (cv::Mat_<double>(1, 5) << -0.1, 0.02, 0, 0, 0);
    cv::Rodrigues(cv::Mat(cv::Vec3d(0.01, -0.015, 0.005)), c.R);
    c.T = (cv::Mat_<double>(3, 1) << -0.12, 0.002, 0.001);
    const cv::Size size(320, 240);
    const cv::Mat texture = test::noiseTexture(cv::Size(1200, 1000), 21);
    const double depth = 1.6;
    const cv::Mat left =
        renderPlane(texture, 0.002, depth, c.M1, c.D1, cv::Mat::eye(3, 3, CV_64F), cv::Mat::zeros(3, 1, CV_64F), size);
    const cv::Mat right = renderPlane(texture, 0.002, depth, c.M2, c.D2, c.R, c.T, size);

    StereoOptions options;
    options.matcher.num_disparities = 48;  // f B / Z = 400 * 0.12 / 1.6 = 30 px
    const StereoPipeline pipeline(c, options);
    const StereoResult r = pipeline.process(left, right, 99);
    ASSERT_TRUE(pipeline.calibration().hasRectification());
    ASSERT_GT(r.scene.points.size(), size.area() / 2);
    EXPECT_EQ(r.scene.timestamp, 99);
    // Points are in the rectified right camera's frame: back to camera 1 by the baseline and R1.
    const StereoCalibration& rc = pipeline.calibration();
    const double baseline = rc.geometry().baseline;
    EXPECT_NEAR(baseline, cv::norm(c.T), 1e-6);
    const cv::Matx33d R1t = cv::Matx33d(rc.R1).t();
    int near = 0;
    for (const Point& p : r.scene.points) {
        const cv::Vec3d in_camera1 = R1t * cv::Vec3d(p.x + baseline, p.y, p.z);
        near += std::abs(in_camera1[2] - depth) < 0.01 * depth;
    }
    EXPECT_GT(near, 0.95 * r.scene.points.size());
}

// A result whose 100 x 100 view holds `points` points, with `counts` for the matched pixels.
StereoResult thinResult(std::size_t points, ReprojectionCounts counts) {
    StereoResult r;
    r.scene.image = Image(100, 100);
    r.scene.points.resize(points);
    r.counts = counts;
    return r;
}

TEST(StereoPipeline, AThinCloudIsToldByWhatBecameOfItsMatches) {
    const StereoOptions options;
    // 1 % of 10,000 pixels is 100 points: 100 pass, 99 do not.
    EXPECT_EQ(thinCloudReason(thinResult(100, {5000, 0, 4900, 5.5}), options), "");
    const std::string beyond = thinCloudReason(thinResult(99, {5000, 0, 4901, 5.85}), options);
    EXPECT_NE(beyond.find("99 points from a 100x100 view"), std::string::npos) << beyond;
    EXPECT_NE(beyond.find("beyond --max-depth 5 m (the nearest at 5.85 m)"), std::string::npos) << beyond;
    const std::string none = thinCloudReason(thinResult(0, {}), options);
    EXPECT_NE(none.find("no pixel was matched"), std::string::npos) << none;
    EXPECT_NE(none.find("--num-disparities"), std::string::npos) << none;
    const std::string infinity = thinCloudReason(thinResult(10, {4000, 3000, 990, 6.0}), options);
    EXPECT_NE(infinity.find("swapped"), std::string::npos) << infinity;
    const std::string few = thinCloudReason(thinResult(40, {60, 0, 20, 7.0}), options);
    EXPECT_NE(few.find("only 1 % of the pixels were matched"), std::string::npos) << few;
}

// A car's stereo pair (Karlsruhe) seen with the default 5 m depth limit: the road begins beyond it.
TEST(StereoPipeline, TheCarsPairUnderTheDefaultDepthLimitSaysRaiseMaxDepth) {
    const auto dir = test::sharedData() / "karlsruhe";
    LANDSITE_REQUIRE_DATA(dir);
    const StereoPipeline pipeline(readStereoCalibration(dir / "calib.txt"), StereoOptions{});
    const StereoResult r =
        pipeline.process(readImageFile(dir / "I1_000000.png"), readImageFile(dir / "I2_000000.png"), 0);
    EXPECT_TRUE(r.scene.points.empty());
    EXPECT_GT(r.counts.matched, 100000u);
    const std::string why = thinCloudReason(r, pipeline.options());
    EXPECT_NE(why.find("raise --max-depth"), std::string::npos) << why;
    StereoOptions far;
    far.max_depth = 60;
    const StereoPipeline deep(readStereoCalibration(dir / "calib.txt"), far);
    const StereoResult ok =
        deep.process(readImageFile(dir / "I1_000000.png"), readImageFile(dir / "I2_000000.png"), 0);
    EXPECT_EQ(thinCloudReason(ok, deep.options()), "") << ok.scene.points.size() << " points";
}

TEST(StereoPipeline, MismatchedImagesAreInputErrors) {
    const StereoCalibration c = parseMiddleburyCalibration(
        "cam0=[500 0 100; 0 500 60; 0 0 1]\ncam1=[500 0 100; 0 500 60; 0 0 1]\nbaseline=100\nwidth=200\nheight=120\n",
        "calib.txt");
    const StereoPipeline pipeline(c, StereoOptions{});
    const cv::Mat a(120, 200, CV_8U, cv::Scalar(1)), b(120, 190, CV_8U, cv::Scalar(1)), big(240, 400, CV_8U);
    try {
        pipeline.process(a, b, 0);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("190x120"), std::string::npos) << e.what();
    }
    EXPECT_THROW(pipeline.process(big, big, 0), InputError);
    EXPECT_THROW(pipeline.process(cv::Mat(), a, 0), InputError);
    StereoOptions bad;
    bad.max_depth = -1;
    EXPECT_THROW(StereoPipeline(c, bad), OptionsError);
}

// Issue 13, item 3: a calibration that claims 30000x30000 images built 7 GB of rectification maps
// before the images showed it was wrong. The maps now wait for the first pair, which is compared
// with the claim first: construction allocates nothing and the mismatch is a one-line InputError.
TEST(StereoPipeline, AClaimedHugeImageSizeIsComparedBeforeAnyMapIsBuilt) {
    StereoCalibration c;
    c.source = "huge.yml";
    c.image_size = cv::Size(30000, 30000);
    c.M1 = (cv::Mat_<double>(3, 3) << 400, 0, 160, 0, 400, 120, 0, 0, 1);
    c.M2 = c.M1.clone();
    c.D1 = cv::Mat::zeros(1, 5, CV_64F);
    c.D2 = cv::Mat::zeros(1, 5, CV_64F);
    c.R = cv::Mat::eye(3, 3, CV_64F);
    c.T = (cv::Mat_<double>(3, 1) << -0.12, 0, 0);
    const StereoPipeline pipeline(c, StereoOptions{});
    EXPECT_FALSE(pipeline.calibration().hasRectification()) << "the rectification was computed up front";
    const cv::Mat image(240, 320, CV_8U, cv::Scalar(7));
    try {
        pipeline.process(image, image, 0);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("320x240"), std::string::npos) << what;
        EXPECT_NE(what.find("huge.yml is for 30000x30000"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace landsite
