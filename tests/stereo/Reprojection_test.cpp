#include "landsite/stereo/Reprojection.h"

#include <cmath>

#include <gtest/gtest.h>

namespace landsite {
namespace {

RectifiedGeometry geometry() {
    RectifiedGeometry g;
    g.f = 500;
    g.cx_left = 40;
    g.cx_right = 44;  // doffs = 4
    g.cy = 30;
    g.baseline = 0.12;
    return g;
}

TEST(Reprojection, EveryPointKeepsItsPixelTheDisparityItsDepthFollowsAndColour) {
    const RectifiedGeometry g = geometry();
    cv::Mat d(60, 80, CV_32F, cv::Scalar(NAN));
    d.at<float>(10, 20) = 26.0f;  // Z = 500 * 0.12 / (26 + 4) = 2 m
    d.at<float>(50, 70) = 56.5f;  // Z = 60 / 60.5
    cv::Mat image(60, 80, CV_8UC3, cv::Scalar(0, 0, 0));
    image.at<cv::Vec3b>(10, 20) = cv::Vec3b(30, 20, 10);  // BGR

    for (ReferenceView view : {ReferenceView::Left, ReferenceView::Right}) {
        const Scene s = reprojectDisparity(d, image, g, view, 5.0, 1234);
        ASSERT_EQ(s.points.size(), 2u);
        EXPECT_EQ(s.timestamp, 1234);
        EXPECT_EQ(s.width(), 80);
        EXPECT_EQ(s.height(), 60);
        const Point& p = s.points[0];
        EXPECT_EQ(p.i, 10);
        EXPECT_EQ(p.j, 20);
        EXPECT_EQ(p.d, (26 + 4) * 256);  // the disparity the depth follows: d + doffs
        EXPECT_FLOAT_EQ(p.z, 2.0f);
        const double cx = view == ReferenceView::Left ? g.cx_left : g.cx_right;
        EXPECT_NEAR(p.x, (20 - cx) * 2.0 / 500, 1e-6);
        EXPECT_NEAR(p.y, (10 - 30) * 2.0 / 500, 1e-6);
        EXPECT_EQ(p.r, 10);
        EXPECT_EQ(p.g, 20);
        EXPECT_EQ(p.b, 30);
        EXPECT_EQ(s.points[1].d, static_cast<int>(std::lround(60.5 * 256)));
        // So every point's z d is the one f B (in 1/256 px), whatever the principal points' offset.
        for (const Point& q : s.points) EXPECT_NEAR(q.z * q.d / 256.0, g.f * g.baseline, 1e-4);
        // The scene image is RGB.
        EXPECT_EQ(s.image.rgb[s.image.sampleIndex(10, 20)], 10);
    }
}

TEST(Reprojection, DepthLimitAndInfinityDropPoints) {
    const RectifiedGeometry g = geometry();
    cv::Mat d(2, 3, CV_32F);
    d.at<float>(0, 0) = 26.0f;   // 2 m
    d.at<float>(0, 1) = 16.0f;   // 3 m
    d.at<float>(0, 2) = 8.5f;    // 4.8 m: kept
    d.at<float>(1, 0) = 6.0f;    // 6 m: dropped
    d.at<float>(1, 1) = -4.0f;   // at infinity: dropped
    d.at<float>(1, 2) = -10.0f;  // behind the camera: dropped
    const cv::Mat grey(2, 3, CV_8U, cv::Scalar(77));
    const Scene s = reprojectDisparity(d, grey, g, ReferenceView::Left, 5.0, 0);
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_NEAR(s.points[2].z, 60.0 / 12.5, 1e-6);
    EXPECT_EQ(s.points[2].r, 77);
    EXPECT_EQ(s.points[2].b, 77);
    EXPECT_EQ(reprojectDisparity(d, grey, g, ReferenceView::Left, 2.5, 0).points.size(), 1u);
    // What became of the six matched pixels: three kept, one beyond 5 m (at 6 m), two at infinity.
    ReprojectionCounts counts;
    reprojectDisparity(d, grey, g, ReferenceView::Left, 5.0, 0, &counts);
    EXPECT_EQ(counts.matched, 6u);
    EXPECT_EQ(counts.beyond_max_depth, 1u);
    EXPECT_NEAR(counts.nearest_beyond_m, 6.0, 1e-9);
    EXPECT_EQ(counts.at_infinity, 2u);
}

}  // namespace
}  // namespace landsite
