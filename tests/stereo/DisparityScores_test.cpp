#include "landsite/stereo/DisparityScores.h"

#include <cmath>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

TEST(DisparityScores, CountsEachMeasureOverNonOccludedPixels) {
    RectifiedGeometry g;
    g.f = 1000;
    g.baseline = 0.1;  // Z = 100 / d metres
    // Ten pixels in one row; truth 20 px everywhere (Z = 5 m).
    cv::Mat truth(1, 10, CV_32F, cv::Scalar(20.0f));
    cv::Mat estimate = truth.clone();
    cv::Mat mask(1, 10, CV_8U, cv::Scalar(255));
    estimate.at<float>(0, 0) = 20.4f;  // good at every threshold
    estimate.at<float>(0, 1) = 20.7f;  // bad at 0.5
    estimate.at<float>(0, 2) = 21.5f;  // bad at 0.5, 1; depth 4.65 m: 7% off
    estimate.at<float>(0, 3) = 17.0f;  // bad at every threshold
    estimate.at<float>(0, 4) = NAN;    // no estimate: bad everywhere
    mask.at<std::uint8_t>(0, 5) = 128; // occluded: not scored, but its estimate is counted as a point
    estimate.at<float>(0, 5) = 40.0f;  // ... a wrong one
    mask.at<std::uint8_t>(0, 6) = 0;   // no ground truth
    truth.at<float>(0, 7) = INFINITY;  // unknown truth

    const DisparityScores s = scoreDisparity(estimate, truth, mask, g);
    // Scored: 0 1 2 3 4 8 9 (7 pixels).
    ASSERT_EQ(s.evaluated, 7);
    EXPECT_NEAR(s.bad_half, 4.0 / 7, 1e-12);
    EXPECT_NEAR(s.bad_1, 3.0 / 7, 1e-12);
    EXPECT_NEAR(s.bad_2, 2.0 / 7, 1e-12);
    EXPECT_NEAR(s.coverage, 6.0 / 7, 1e-12);
    EXPECT_NEAR(s.mae, (0.4 + 0.7 + 1.5 + 3.0) / 6, 1e-5);
    // Within 5% of 5 m: 0 (4.90 m), 1 (4.83 m), 8, 9; not 2 (4.65 m) nor 3 (5.88 m).
    EXPECT_NEAR(s.depth_within_5, 4.0 / 7, 1e-12);
    // Points on pixels with truth: 0 1 2 3 5 8 9 (7); wrong: 2, 3, 5.
    EXPECT_NEAR(s.wrong_points, 3.0 / 7, 1e-12);
}

TEST(DisparityScores, SizesMustAgree) {
    RectifiedGeometry g;
    g.f = 1;
    g.baseline = 1;
    EXPECT_THROW(scoreDisparity(cv::Mat(2, 2, CV_32F), cv::Mat(2, 3, CV_32F), cv::Mat(2, 3, CV_8U), g), InputError);
    EXPECT_THROW(scoreDisparity(cv::Mat(2, 2, CV_32F), cv::Mat(2, 2, CV_32F), cv::Mat(2, 2, CV_32F), g), InputError);
}

}  // namespace
}  // namespace landsite
