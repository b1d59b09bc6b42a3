#include "landsite/capture/SimRigRenderer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/StandingObject.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

using test::groundBelow;

TEST(SimRigRenderer, ColourIsAPropertyOfThePointNotTheEye) {
    const SimRigRenderer r({groundBelow(2.0)}, 5);
    const Eigen::Vector3d target(0.31, -0.17, 2.0), right_eye(-0.12, 0, 0);
    const auto a = r.caster().nearest(Eigen::Vector3d::Zero(), target);
    const auto b = r.caster().nearest(right_eye, target - right_eye);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->t, 1.0, 1e-9);
    EXPECT_NEAR(b->t, 1.0, 1e-9);
    EXPECT_LT((r.colour(*a, Eigen::Vector3d::Zero(), target) - r.colour(*b, right_eye, target - right_eye)).norm(), 1e-9);
}

TEST(SimRigRenderer, TexturesHaveDetailForMatching) {
    const SimRigRenderer r({groundBelow(2.44)}, 1);
    StereoCamera camera = StereoCamera::bumblebee2(160, 120);
    cv::Mat ids;
    const cv::Mat image = r.render(camera, Eigen::Vector3d::Zero(), 1, &ids);
    ASSERT_EQ(image.type(), CV_8UC3);
    EXPECT_EQ(cv::countNonZero(ids != 0), 0);
    cv::Mat grey, dx;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    cv::Sobel(grey, dx, CV_32F, 1, 0);
    cv::Scalar mean, sigma;
    cv::meanStdDev(cv::abs(dx), mean, sigma);
    EXPECT_GT(mean[0], 20.0);  // plenty of horizontal gradient at the pixel scale
}

TEST(SimRigRenderer, ThePixelsSeeTheObjectsThatStandThere) {
    std::vector<SceneObject> objects{groundBelow(2.0)};
    objects.push_back(test::standingObject(1, SurfaceLabel::Box, "box", {0, 0, 1.8}, {0.4, 0.4, 0.4}));
    const SimRigRenderer r(objects, 1);
    StereoCamera camera = StereoCamera::bumblebee2(160, 120);
    cv::Mat ids;
    r.render(camera, Eigen::Vector3d::Zero(), 2, &ids);
    EXPECT_EQ(ids.at<int>(60, 80), 1);  // the centre sees the box
    EXPECT_EQ(ids.at<int>(2, 2), 0);    // a corner the ground
    // The box's top, 0.4 m across at 1.6 m: f * 0.4 / 1.6 pixels wide.
    const int across = cv::countNonZero(ids.row(60) == 1);
    EXPECT_NEAR(across, camera.focal_px * 0.4 / 1.6, 2.0);
}

TEST(SimRigRenderer, UnknownShapesAreRefused) {
    SceneObject cone = groundBelow(1.0);
    cone.shape = "cone";
    EXPECT_THROW(SimRigRenderer({cone}, 1), InputError);
}

}  // namespace
}  // namespace landsite
