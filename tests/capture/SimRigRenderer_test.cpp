#include "landsite/capture/SimRigRenderer.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/StandingObject.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

constexpr double kPi = 3.14159265358979323846;

SceneObject ground(double height) {
    SceneObject g;
    g.id = 0;
    g.label = SurfaceLabel::Ground;
    g.shape = "plane";
    g.centre = {0, 0, height};
    g.axes.col(0) = Eigen::Vector3d(0, 1, 0);
    g.axes.col(1) = Eigen::Vector3d(1, 0, 0);
    g.axes.col(2) = Eigen::Vector3d(0, 0, -1);  // up, toward the camera
    return g;
}

SceneObject object(int id, SurfaceLabel label, const std::string& shape, Eigen::Vector3d centre, Eigen::Vector3d size) {
    return test::standingObject(id, label, shape, centre, size);
}

TEST(SimRigRenderer, RaysHitTheNearestSurface) {
    std::vector<SceneObject> objects{ground(2.0)};
    // A box 0.2 m tall standing at x = 0.5; a wedge at x = -0.5 rising 0.3 m along +x; a half barrel
    // of radius 0.25 at y = 0.6.
    objects.push_back(object(1, SurfaceLabel::Box, "box", {0.5, 0, 1.9}, {0.2, 0.2, 0.2}));
    objects.push_back(object(2, SurfaceLabel::Ramp, "wedge", {-0.5, 0, 2.0}, {0.4, 0.2, 0.3}));
    objects.push_back(object(3, SurfaceLabel::Barrel, "half_cylinder", {0, 0.6, 2.0}, {0.5, 0.5, 0.25}));
    const SimRigRenderer r(objects, 1);
    const Eigen::Vector3d eye = Eigen::Vector3d::Zero();
    auto at = [&](double x, double y) { return r.cast(eye, Eigen::Vector3d(x / 2.0, y / 2.0, 1.0)); };

    auto g = at(0, 0);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->object, 0);
    EXPECT_NEAR(g->point.z(), 2.0, 1e-9);
    EXPECT_NEAR(g->normal.z(), -1.0, 1e-9);

    auto box = r.cast(eye, Eigen::Vector3d(0.5 / 1.8, 0, 1));  // towards the box's top centre
    ASSERT_TRUE(box);
    EXPECT_EQ(box->object, 1);
    EXPECT_NEAR(box->point.z(), 1.8, 1e-9);

    // The wedge's top at its middle is 0.15 m up, sloped atan(0.3 / 0.4) = 36.87 degrees.
    auto wedge = r.cast(eye, Eigen::Vector3d(-0.5 / 1.85, 0, 1));
    ASSERT_TRUE(wedge);
    EXPECT_EQ(wedge->object, 2);
    EXPECT_NEAR(wedge->point.z(), 1.85, 1e-6);
    EXPECT_NEAR(std::acos(-wedge->normal.z()) * 180 / kPi, std::atan(0.3 / 0.4) * 180 / kPi, 1e-6);

    // The barrel's crest is r above the ground.
    auto barrel = r.cast(eye, Eigen::Vector3d(0, 0.6 / 1.75, 1));
    ASSERT_TRUE(barrel);
    EXPECT_EQ(barrel->object, 3);
    EXPECT_NEAR(barrel->point.z(), 1.75, 1e-6);

    // From another eye the same box top point is hit where it is.
    auto side = r.cast(Eigen::Vector3d(-0.12, 0, 0), Eigen::Vector3d((0.5 + 0.12) / 1.8, 0, 1));
    ASSERT_TRUE(side);
    EXPECT_EQ(side->object, 1);
    EXPECT_NEAR(side->point.x(), 0.5, 1e-9);
}

TEST(SimRigRenderer, ColourIsAPropertyOfThePointNotTheEye) {
    const SimRigRenderer r({ground(2.0)}, 5);
    const Eigen::Vector3d target(0.31, -0.17, 2.0);
    auto a = r.cast(Eigen::Vector3d::Zero(), target);
    auto b = r.cast(Eigen::Vector3d(-0.12, 0, 0), target - Eigen::Vector3d(-0.12, 0, 0));
    ASSERT_TRUE(a && b);
    EXPECT_LT((a->point - b->point).norm(), 1e-9);
    EXPECT_LT((r.colour(*a) - r.colour(*b)).norm(), 1e-9);
}

TEST(SimRigRenderer, TexturesHaveDetailForMatching) {
    const SimRigRenderer r({ground(2.44)}, 1);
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

TEST(SimRigRenderer, UnknownShapesAreRefused) {
    SceneObject cone = ground(1.0);
    cone.shape = "cone";
    EXPECT_THROW(SimRigRenderer({cone}, 1), InputError);
}

}  // namespace
}  // namespace landsite
