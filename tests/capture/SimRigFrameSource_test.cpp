#include "landsite/capture/SimRigFrameSource.h"

#include <cmath>

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/OptionsErrorOf.h"
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"
#include "landsite/core/Units.h"
#include "landsite/synth/SceneCaster.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite {
namespace {


struct PlaneFitResult {
    Eigen::Vector3d normal, centroid;
    std::size_t points = 0;
};

// Total least squares over the scene's points whose reference pixel is set in `mask`.
PlaneFitResult fitPlane(const Scene& scene, const cv::Mat& mask) {
    std::vector<Eigen::Vector3d> pts;
    for (const Point& p : scene.points)
        if (mask.at<uchar>(p.i, p.j)) pts.emplace_back(p.x, p.y, p.z);
    PlaneFitResult r;
    r.points = pts.size();
    if (pts.size() < 3) return r;
    r.centroid = Eigen::Vector3d::Zero();
    for (const auto& q : pts) r.centroid += q;
    r.centroid /= double(pts.size());
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const auto& q : pts) c += (q - r.centroid) * (q - r.centroid).transpose();
    r.normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c).eigenvectors().col(0);
    if (r.normal.z() > 0) r.normal = -r.normal;  // towards the camera
    return r;
}

// Pixels that see `object` (and, when `face` is given, that face of it), eroded so that no block
// straddles two surfaces.
cv::Mat pixelsOf(const SimRigTruth& truth, int object, const Eigen::Vector3d* face, int erode) {
    cv::Mat mask = truth.object_ids == object;
    if (face) {
        const synth::SceneCaster caster(truth.objects);
        for (int i = 0; i < mask.rows; ++i)
            for (int j = 0; j < mask.cols; ++j) {
                if (!mask.at<uchar>(i, j)) continue;
                const auto hit = caster.nearest(Eigen::Vector3d::Zero(), truth.camera.ray(i, j));
                if (!hit || hit->normal.dot(*face) < 0.999) mask.at<uchar>(i, j) = 0;
            }
    }
    cv::erode(mask, mask, cv::Mat(), cv::Point(-1, -1), erode);
    return mask;
}

int indexOf(const SimRigTruth& truth, SurfaceLabel label) {
    for (std::size_t k = 0; k < truth.objects.size(); ++k)
        if (truth.objects[k].label == label) return static_cast<int>(k);
    return -1;
}

// The depth error of a quarter-pixel disparity error at depth z: SGBM's parabola subpixel fit pulls
// disparities toward whole pixels by up to about that (0.14 px measured at 2.44 m).
double stereoTolerance(const StereoCamera& c, double z) { return z * z / (c.focal_px * c.baseline_m) * 0.25; }

class PalletTilts : public ::testing::TestWithParam<double> {};

// The thesis's Table 7 angles: the point cloud viewer estimated each within 2 degrees; the
// simulated rig's cloud gives each within 1.
TEST_P(PalletTilts, GroundHeightAndPalletSlope) {
    SimRigOptions o;
    o.tilt_deg = GetParam();
    SimRigFrameSource source(o);
    const auto frame = source.next();
    ASSERT_TRUE(frame);
    const StereoPipeline pipeline(*source.calibration(), StereoOptions{});
    const StereoResult r = pipeline.process(frame->left, frame->right, frame->timestamp);
    const SimRigTruth& truth = source.truth();

    const PlaneFitResult g = fitPlane(r.scene, pixelsOf(truth, 0, nullptr, 5));
    ASSERT_GT(g.points, 50000u);
    const double height = std::abs(g.normal.dot(g.centroid));
    EXPECT_NEAR(height, 2.44, stereoTolerance(truth.camera, 2.44));
    EXPECT_LT(degrees(std::acos(std::min(1.0, g.normal.dot(truth.up)))), 0.5);

    const int pallet = indexOf(truth, SurfaceLabel::Pallet);
    ASSERT_GE(pallet, 0);
    const Eigen::Vector3d top = truth.objects[pallet].top_normal;
    const PlaneFitResult p = fitPlane(r.scene, pixelsOf(truth, pallet, &top, 3));
    ASSERT_GT(p.points, 20000u);
    const double slope = degrees(std::acos(std::min(1.0, std::abs(p.normal.dot(truth.up)))));
    EXPECT_NEAR(slope, GetParam(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Table7, PalletTilts, ::testing::Values(0.0, 4.10, 13.07, 15.89, 21.29, 26.52),
                         [](const auto& info) {
                             std::string name = std::to_string(static_cast<int>(std::lround(info.param * 100)));
                             return "tilt_" + name;
                         });

TEST(SimRigFrameSource, TheThesisDescentOneFramePerHeight) {
    SimRigOptions o;
    o.heights = {2.44, 2.11, 1.42};
    o.width = 320;  // quarter size keeps this quick; the field of view stays the Bumblebee's
    o.height = 240;
    SimRigFrameSource source(o);
    const auto calibration = *source.calibration();
    EXPECT_NEAR(calibration.geometry().baseline, 0.12, 1e-12);
    EXPECT_NEAR(calibration.geometry().f, 493.0 / 2, 1e-9);
    const StereoPipeline pipeline(calibration, StereoOptions{});
    for (double h : o.heights) {
        const auto frame = source.next();
        ASSERT_TRUE(frame) << h;
        EXPECT_NE(frame->name.find("sim"), std::string::npos);
        EXPECT_DOUBLE_EQ(source.truth().height_m, h);
        const StereoResult r = pipeline.process(frame->left, frame->right, frame->timestamp);
        const PlaneFitResult g = fitPlane(r.scene, pixelsOf(source.truth(), 0, nullptr, 4));
        ASSERT_GT(g.points, 5000u) << h;
        EXPECT_NEAR(std::abs(g.normal.dot(g.centroid)), h, stereoTolerance(source.truth().camera, h)) << h;
    }
    EXPECT_FALSE(source.next().has_value());
}

TEST(SimRigFrameSource, FramesDifferOnlyBySensorNoise) {
    SimRigOptions o;
    o.width = 160;
    o.height = 120;
    o.supersample = 1;
    o.repeat = true;
    o.sensor_noise = 2.0;
    SimRigFrameSource source(o);
    const auto a = source.next(), b = source.next();
    ASSERT_TRUE(a && b);
    cv::Mat diff;
    cv::absdiff(a->left, b->left, diff);
    EXPECT_GT(cv::norm(diff, cv::NORM_INF), 0.0);        // different noise each frame
    EXPECT_LT(cv::mean(diff)[0], 4.0);                    // ... and nothing else
    EXPECT_THROW(SimRigFrameSource(SimRigOptions{{}}), OptionsError);
    SimRigOptions bad;
    bad.tilt_deg = 95;
    EXPECT_THROW(SimRigFrameSource{bad}, OptionsError);
    // Issue 13, item 11: `--baseline 0` was told "must be 0 to 5 m", which 0 is.
    SimRigOptions flat;
    flat.baseline_m = 0;
    try {
        SimRigFrameSource{flat};
        FAIL() << "no OptionsError";
    } catch (const OptionsError& e) {
        EXPECT_EQ(std::string(e.what()), "--baseline must be more than 0 and less than 5 m, got 0");
    }
}

TEST(SimRigFrameSource, OptionErrorsNameTheirFlag) {
    const std::vector<std::pair<std::function<void(SimRigOptions&)>, std::string>> bad = {
        {[](SimRigOptions& o) { o.heights = {}; }, "--sim-height"},
        {[](SimRigOptions& o) { o.heights = {80.0}; }, "--sim-height"},
        {[](SimRigOptions& o) { o.tilt_deg = 95; }, "--tilt"},
        {[](SimRigOptions& o) { o.focal_px = -1; }, "--focal"},
        {[](SimRigOptions& o) { o.width = 16; }, "--sim-size"},
        {[](SimRigOptions& o) { o.sensor_noise = 100; }, "--sensor-noise"},
    };
    for (const auto& [change, flag] : bad) {
        SimRigOptions o;
        change(o);
        const std::string message = test::optionsErrorOf([&] { o.check(); });
        EXPECT_TRUE(test::namesFlagFirst(message, flag)) << flag << ": " << message;
    }
}

}  // namespace
}  // namespace landsite
