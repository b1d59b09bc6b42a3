#include "landsite/capture/FrameLayout.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

// A frame whose left view is all `l` and right view all `r`, in the given layout.
cv::Mat twoViews(FrameLayout layout, cv::Size view, uchar l, uchar r) {
    const cv::Mat left(view, CV_8U, cv::Scalar(l)), right(view, CV_8U, cv::Scalar(r));
    cv::Mat frame;
    if (layout == FrameLayout::SideBySide) cv::hconcat(left, right, frame);
    if (layout == FrameLayout::TopBottom) cv::vconcat(left, right, frame);
    return frame;
}

TEST(FrameLayout, SideBySideAndTopBottom) {
    for (FrameLayout layout : {FrameLayout::SideBySide, FrameLayout::TopBottom}) {
        const cv::Mat frame = twoViews(layout, cv::Size(8, 6), 10, 200);
        auto [left, right] = splitStereoFrame(frame, {layout, BayerPattern::None, false});
        EXPECT_EQ(left.size(), cv::Size(8, 6));
        EXPECT_EQ(right.size(), cv::Size(8, 6));
        EXPECT_EQ(cv::countNonZero(left != 10), 0);
        EXPECT_EQ(cv::countNonZero(right != 200), 0);
        auto [l2, r2] = splitStereoFrame(frame, {layout, BayerPattern::None, true});
        EXPECT_EQ(l2.at<uchar>(0, 0), 200);
        EXPECT_EQ(r2.at<uchar>(0, 0), 10);
    }
    EXPECT_THROW(splitStereoFrame(cv::Mat(4, 7, CV_8U), {FrameLayout::SideBySide}), InputError);
    EXPECT_THROW(splitStereoFrame(cv::Mat(5, 8, CV_8U), {FrameLayout::TopBottom}), InputError);
    EXPECT_THROW(splitStereoFrame(cv::Mat(), {}), InputError);
}

TEST(FrameLayout, InterleavedBytesAreRightThenLeft) {
    // Little-endian 16-bit pixels: value 0x1234 stores byte 0 = 0x34 (right), byte 1 = 0x12 (left).
    cv::Mat raw(3, 4, CV_16UC1, cv::Scalar(0x1234));
    raw.at<std::uint16_t>(1, 2) = 0xA0B0;
    auto [left, right] = splitStereoFrame(raw, {FrameLayout::Interleaved16});
    ASSERT_EQ(left.type(), CV_8UC1);
    EXPECT_EQ(left.size(), cv::Size(4, 3));
    if (cv::Mat(1, 1, CV_16UC1, cv::Scalar(0x0102)).data[0] == 0x02) {  // a little-endian host
        EXPECT_EQ(left.at<uchar>(0, 0), 0x12);
        EXPECT_EQ(right.at<uchar>(0, 0), 0x34);
        EXPECT_EQ(left.at<uchar>(1, 2), 0xA0);
        EXPECT_EQ(right.at<uchar>(1, 2), 0xB0);
    }
    // The same bytes as two channels, in memory order.
    cv::Mat bytes(2, 2, CV_8UC2, cv::Scalar(7, 9));
    auto [l2, r2] = splitStereoFrame(bytes, {FrameLayout::Interleaved16});
    EXPECT_EQ(l2.at<uchar>(1, 1), 9);
    EXPECT_EQ(r2.at<uchar>(1, 1), 7);
    EXPECT_THROW(splitStereoFrame(cv::Mat(2, 2, CV_8UC1), {FrameLayout::Interleaved16}), InputError);
    EXPECT_THROW(splitStereoFrame(cv::Mat(2, 2, CV_8UC3), {FrameLayout::Interleaved16}), InputError);
}

// A mosaic of a constant colour (B, G, R) with the given 2x2 pattern.
cv::Mat mosaic(const std::string& pattern, cv::Size size, cv::Vec3b bgr) {
    cv::Mat m(size, CV_8U);
    for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c) {
            const char ch = pattern[(r % 2) * 2 + (c % 2)];
            m.at<uchar>(r, c) = ch == 'B' ? bgr[0] : ch == 'G' ? bgr[1] : bgr[2];
        }
    return m;
}

TEST(FrameLayout, DemosaicEveryPattern) {
    const cv::Vec3b colour(30, 120, 220);
    for (auto [name, pattern] : {std::pair{"RGGB", BayerPattern::Rggb}, {"BGGR", BayerPattern::Bggr},
                                 {"GRBG", BayerPattern::Grbg}, {"GBRG", BayerPattern::Gbrg}}) {
        const cv::Mat bgr = demosaic(mosaic(name, cv::Size(16, 12), colour), pattern);
        ASSERT_EQ(bgr.type(), CV_8UC3);
        const cv::Vec3b inside = bgr.at<cv::Vec3b>(6, 7);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(inside[k], colour[k], 2) << name << " channel " << k;
    }
    // Sixteen bits keep their depth.
    cv::Mat wide;
    mosaic("RGGB", cv::Size(8, 8), colour).convertTo(wide, CV_16U, 256);
    EXPECT_EQ(demosaic(wide, BayerPattern::Rggb).type(), CV_16UC3);
    EXPECT_THROW(demosaic(cv::Mat(4, 4, CV_8UC3), BayerPattern::Rggb), InputError);
}

TEST(FrameLayout, BayerHalvesKeepTheirPhase) {
    // Side by side with views 6 wide... and 7 wide: the right view of the second starts on an odd
    // column, where the sensor's RGGB reads GRBG.
    EXPECT_EQ(shiftedPattern(BayerPattern::Rggb, 1, 0), BayerPattern::Grbg);
    EXPECT_EQ(shiftedPattern(BayerPattern::Rggb, 0, 1), BayerPattern::Gbrg);
    EXPECT_EQ(shiftedPattern(BayerPattern::Rggb, 1, 1), BayerPattern::Bggr);
    EXPECT_EQ(shiftedPattern(BayerPattern::Gbrg, 2, 4), BayerPattern::Gbrg);
    const cv::Vec3b colour(200, 90, 40);
    for (int view_width : {6, 7}) {
        const cv::Mat frame = mosaic("RGGB", cv::Size(2 * view_width, 8), colour);
        auto [left, right] = splitStereoFrame(frame, {FrameLayout::SideBySide, BayerPattern::Rggb});
        for (const cv::Mat& v : {left, right}) {
            const cv::Vec3b inside = v.at<cv::Vec3b>(4, 3);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(inside[k], colour[k], 2) << view_width << " channel " << k;
        }
    }
    // Interleaved Bayer: each byte plane is a mosaic of its own.
    const cv::Mat l = mosaic("BGGR", cv::Size(8, 8), colour), r = mosaic("BGGR", cv::Size(8, 8), cv::Vec3b(10, 20, 30));
    cv::Mat raw;
    cv::merge(std::vector<cv::Mat>{r, l}, raw);
    auto [left, right] = splitStereoFrame(raw, {FrameLayout::Interleaved16, BayerPattern::Bggr});
    EXPECT_NEAR(left.at<cv::Vec3b>(4, 4)[0], 200, 2);
    EXPECT_NEAR(right.at<cv::Vec3b>(4, 4)[2], 30, 2);
}

// The halves are views into the frame, not copies: what decodes a view straight from the driver's
// bytes relies on it.
TEST(FrameLayout, HalvesAreViewsIntoTheFrame) {
    const cv::Mat frame(6, 8, CV_8UC2, cv::Scalar(1, 2));
    const auto [left, right] = frameHalves(frame, FrameLayout::SideBySide);
    EXPECT_EQ(left.size(), cv::Size(4, 6));
    EXPECT_EQ(left.data, frame.data);
    EXPECT_EQ(right.data, frame.data + 4 * frame.elemSize());
    const auto [top, bottom] = frameHalves(frame, FrameLayout::TopBottom);
    EXPECT_EQ(top.size(), cv::Size(8, 3));
    EXPECT_EQ(bottom.data, frame.data + 3 * frame.step[0]);
    EXPECT_THROW(frameHalves(frame, FrameLayout::Interleaved16), InputError);
    EXPECT_THROW(frameHalves(cv::Mat(6, 7, CV_8UC2), FrameLayout::SideBySide), InputError);
    EXPECT_THROW(frameHalves(cv::Mat(5, 8, CV_8UC2), FrameLayout::TopBottom), InputError);
}

TEST(FrameLayout, Spellings) {
    EXPECT_EQ(parseFrameLayout("sbs"), FrameLayout::SideBySide);
    EXPECT_EQ(parseFrameLayout("top-bottom"), FrameLayout::TopBottom);
    EXPECT_EQ(parseFrameLayout("interleaved16"), FrameLayout::Interleaved16);
    EXPECT_THROW(parseFrameLayout("diagonal"), OptionsError);
    EXPECT_EQ(parseBayerPattern("gbrg"), BayerPattern::Gbrg);
    EXPECT_THROW(parseBayerPattern("rgb"), OptionsError);
    EXPECT_STREQ(toString(FrameLayout::TopBottom), "tb");
}

}  // namespace
}  // namespace landsite
