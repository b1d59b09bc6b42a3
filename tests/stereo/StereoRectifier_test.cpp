#include "landsite/stereo/StereoRectifier.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

StereoCalibration rectifiedCalibration(cv::Size size) {
    StereoCalibration c = parseMiddleburyCalibration(
        "cam0=[500 0 100; 0 500 60; 0 0 1]\ncam1=[500 0 100; 0 500 60; 0 0 1]\nbaseline=100\nwidth=" +
            std::to_string(size.width) + "\nheight=" + std::to_string(size.height) + "\n",
        "calib.txt");
    return c;
}

TEST(StereoRectifier, ARectifiedPairPassesThrough) {
    const StereoRectifier rectifier(rectifiedCalibration(cv::Size(200, 120)), cv::Size(200, 120));
    cv::Mat left(120, 200, CV_8U, cv::Scalar(3)), right(120, 200, CV_8U, cv::Scalar(4)), lo, ro;
    rectifier.rectify(left, right, lo, ro);
    EXPECT_EQ(lo.data, left.data);
    EXPECT_EQ(ro.data, right.data);
}

TEST(StereoRectifier, SizesMustMatchTheCalibration) {
    try {
        StereoRectifier(rectifiedCalibration(cv::Size(200, 120)), cv::Size(320, 240));
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("200x120"), std::string::npos) << e.what();
    }
    const StereoRectifier rectifier(rectifiedCalibration(cv::Size(200, 120)), cv::Size(200, 120));
    cv::Mat small(100, 200, CV_8U), lo, ro;
    EXPECT_THROW(rectifier.rectify(small, small, lo, ro), InputError);
}

TEST(StereoRectifier, RawCamerasAreUndistortedAndRowAligned) {
    StereoCalibration c;
    c.M1 = (cv::Mat_<double>(3, 3) << 400, 0, 160, 0, 400, 120, 0, 0, 1);
    c.M2 = (cv::Mat_<double>(3, 3) << 410, 0, 165, 0, 410, 118, 0, 0, 1);
    c.D1 = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0, 0, 0);
    c.D2 = (cv::Mat_<double>(1, 5) << -0.15, 0.02, 0, 0, 0);
    cv::Rodrigues(cv::Mat(cv::Vec3d(0.02, -0.03, 0.01)), c.R);
    c.T = (cv::Mat_<double>(3, 1) << -0.1, 0.004, 0.002);
    const StereoRectifier rectifier(c, cv::Size(320, 240));
    const StereoCalibration& r = rectifier.calibration();
    ASSERT_TRUE(r.hasRectification());
    EXPECT_EQ(r.image_size, cv::Size(320, 240));
    // A point seen by both raw cameras lands on one row of both rectified images.
    const cv::Point3d X(0.15, -0.1, 1.5);
    std::vector<cv::Point2d> l, rr;
    cv::projectPoints(std::vector<cv::Point3d>{X}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), c.M1, c.D1, l);
    cv::Mat rvec;
    cv::Rodrigues(c.R, rvec);
    cv::projectPoints(std::vector<cv::Point3d>{X}, rvec, c.T, c.M2, c.D2, rr);
    std::vector<cv::Point2d> lu, ru;
    cv::undistortPoints(l, lu, r.M1, r.D1, r.R1, r.P1);
    cv::undistortPoints(rr, ru, r.M2, r.D2, r.R2, r.P2);
    EXPECT_NEAR(lu[0].y, ru[0].y, 1e-6);
    // ... and the disparity gives back its depth (in the rectified frame, rotated by R1).
    const RectifiedGeometry g = r.geometry();
    cv::Mat Xr = r.R1 * cv::Mat(cv::Vec3d(X.x, X.y, X.z));
    EXPECT_NEAR(g.depth(lu[0].x - ru[0].x), Xr.at<double>(2), 1e-6);
}

}  // namespace
}  // namespace landsite
