#include "landsite/stereo/Pfm.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "StereoTestData.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::string floatBytes(std::initializer_list<float> values, bool big_endian) {
    std::string out;
    for (float v : values) {
        std::uint32_t u;
        std::memcpy(&u, &v, 4);
        if (big_endian) u = __builtin_bswap32(u);
        out.append(reinterpret_cast<const char*>(&u), 4);
    }
    return out;
}

TEST(Pfm, RowsAreStoredBottomToTop) {
    // File rows: bottom (1 2 3), then top (4 5 6).
    const std::string bytes = "Pf\n3 2\n-1.0\n" + floatBytes({1, 2, 3, 4, 5, 6}, false);
    const cv::Mat m = parsePfm(bytes, "test.pfm");
    ASSERT_EQ(m.type(), CV_32FC1);
    ASSERT_EQ(m.cols, 3);
    ASSERT_EQ(m.rows, 2);
    EXPECT_FLOAT_EQ(m.at<float>(0, 0), 4);
    EXPECT_FLOAT_EQ(m.at<float>(0, 2), 6);
    EXPECT_FLOAT_EQ(m.at<float>(1, 0), 1);
    EXPECT_FLOAT_EQ(m.at<float>(1, 1), 2);
}

TEST(Pfm, PositiveScaleMeansBigEndian) {
    const std::string bytes = "Pf\n2 1\n1.0\n" + floatBytes({1.5f, -2.25f}, true);
    const cv::Mat m = parsePfm(bytes, "big.pfm");
    EXPECT_FLOAT_EQ(m.at<float>(0, 0), 1.5f);
    EXPECT_FLOAT_EQ(m.at<float>(0, 1), -2.25f);
}

TEST(Pfm, ThreeChannelsAndInfinityRoundTrip) {
    cv::Mat m(4, 5, CV_32FC3);
    cv::randu(m, -100, 100);
    m.at<cv::Vec3f>(2, 3)[1] = INFINITY;
    cv::Mat back = parsePfm(formatPfm(m), "rt.pfm");
    ASSERT_EQ(back.type(), CV_32FC3);
    EXPECT_TRUE(std::isinf(back.at<cv::Vec3f>(2, 3)[1]));
    back.at<cv::Vec3f>(2, 3)[1] = 0;
    m.at<cv::Vec3f>(2, 3)[1] = 0;
    EXPECT_EQ(cv::norm(m, back, cv::NORM_INF), 0.0);
}

TEST(Pfm, ReadsMiddleburyGroundTruth) {
    const auto path = test::middlebury("Adirondack") / "disp0GT.pfm";
    LANDSITE_REQUIRE_DATA(path);
    const cv::Mat gt = readPfm(path);
    ASSERT_EQ(gt.cols, 718);
    ASSERT_EQ(gt.rows, 496);
    double lo = 1e9, hi = -1e9;
    int finite = 0;
    for (int r = 0; r < gt.rows; ++r)
        for (int c = 0; c < gt.cols; ++c) {
            const float v = gt.at<float>(r, c);
            if (!std::isfinite(v)) continue;
            ++finite;
            lo = std::min<double>(lo, v);
            hi = std::max<double>(hi, v);
        }
    // The README's range for Adirondack: 9.5 - 63.0 px.
    EXPECT_NEAR(lo, 9.5, 0.1);
    EXPECT_NEAR(hi, 63.0, 0.1);
    EXPECT_GT(finite, gt.total() * 8 / 10);
}

TEST(Pfm, MalformedFilesAreInputErrors) {
    EXPECT_THROW(parsePfm("P6\n3 2\n255\n", "a.pfm"), InputError);
    EXPECT_THROW(parsePfm("Pf\n3\n-1\n", "b.pfm"), InputError);
    EXPECT_THROW(parsePfm("Pf\n3 2\n0\n" + floatBytes({1, 2, 3, 4, 5, 6}, false), "c.pfm"), InputError);
    EXPECT_THROW(parsePfm("Pf\n3 2\n-1\n" + floatBytes({1, 2, 3}, false), "d.pfm"), InputError);
    EXPECT_THROW(parsePfm("Pf\n-3 2\n-1\n", "e.pfm"), InputError);
    EXPECT_THROW(parsePfm("Pf", "f.pfm"), InputError);
    EXPECT_THROW(readPfm("/nonexistent/disp.pfm"), InputError);
    try {
        parsePfm("Pf\n3 2\n-1\n" + floatBytes({1, 2, 3}, false), "short.pfm");
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("short.pfm"), std::string::npos);
    }
}

}  // namespace
}  // namespace landsite
