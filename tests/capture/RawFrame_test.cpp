#include "landsite/capture/RawFrame.h"

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

TEST(RawFrame, YuyvGreyIsGrey) {
    // Y 128, U V 128 (no colour) for 4x2 pixels: Y0 U Y1 V.
    std::vector<std::uint8_t> bytes(4 * 2 * 2, 128);
    bytes[0] = 50;  // the first pixel darker
    const cv::Mat bgr = decodeRawFrame(bytes.data(), bytes.size(), 4, 2, PixelCoding::Yuyv, FrameLayout::SideBySide);
    ASSERT_EQ(bgr.type(), CV_8UC3);
    EXPECT_NEAR(bgr.at<cv::Vec3b>(1, 3)[1], 128, 3);
    EXPECT_LT(bgr.at<cv::Vec3b>(0, 0)[0], 60);
}

TEST(RawFrame, InterleavedKeepsTheBytes) {
    std::vector<std::uint8_t> bytes{1, 2, 3, 4, 5, 6, 7, 8};
    const cv::Mat raw = decodeRawFrame(bytes.data(), bytes.size(), 2, 2, PixelCoding::Yuyv, FrameLayout::Interleaved16);
    ASSERT_EQ(raw.type(), CV_8UC2);
    EXPECT_EQ(raw.at<cv::Vec2b>(1, 0), cv::Vec2b(5, 6));
    bytes[5] = 99;  // the decoded frame is a copy: the driver may reuse its buffer
    EXPECT_EQ(raw.at<cv::Vec2b>(1, 0)[1], 6);
    EXPECT_THROW(decodeRawFrame(bytes.data(), bytes.size(), 2, 2, PixelCoding::Grey8, FrameLayout::Interleaved16), InputError);
    EXPECT_THROW(decodeRawFrame(bytes.data(), bytes.size(), 2, 2, PixelCoding::Mjpeg, FrameLayout::Interleaved16), InputError);
}

TEST(RawFrame, Grey16IsLittleEndian) {
    std::vector<std::uint8_t> bytes{0x34, 0x12, 0xff, 0x00};
    const cv::Mat m = decodeRawFrame(bytes.data(), bytes.size(), 2, 1, PixelCoding::Grey16, FrameLayout::SideBySide);
    ASSERT_EQ(m.type(), CV_16UC1);
    EXPECT_EQ(m.at<std::uint16_t>(0, 0), 0x1234);
    EXPECT_EQ(m.at<std::uint16_t>(0, 1), 0x00ff);
}

TEST(RawFrame, RgbBecomesBgrAndMjpegDecodes) {
    std::vector<std::uint8_t> rgb{10, 20, 30, 40, 50, 60};
    const cv::Mat bgr = decodeRawFrame(rgb.data(), rgb.size(), 2, 1, PixelCoding::Rgb24, FrameLayout::SideBySide);
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));

    const cv::Mat image(16, 32, CV_8UC3, cv::Scalar(40, 90, 160));
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", image, jpeg);
    const cv::Mat decoded = decodeRawFrame(jpeg.data(), jpeg.size(), 32, 16, PixelCoding::Mjpeg, FrameLayout::SideBySide);
    EXPECT_NEAR(decoded.at<cv::Vec3b>(8, 8)[2], 160, 4);
    EXPECT_THROW(decodeRawFrame(jpeg.data(), jpeg.size(), 64, 16, PixelCoding::Mjpeg, FrameLayout::SideBySide), InputError);
    std::vector<std::uint8_t> junk(100, 7);
    EXPECT_THROW(decodeRawFrame(junk.data(), junk.size(), 32, 16, PixelCoding::Mjpeg, FrameLayout::SideBySide), InputError);
}

// The driver reuses its buffer for the next frame: whatever the coding, the decoded image must
// hold its own pixels, and writing over the buffer afterwards must not change it.
TEST(RawFrame, EveryCodingDecodesIntoPixelsOfItsOwn) {
    for (const PixelCoding coding : {PixelCoding::Yuyv, PixelCoding::Uyvy, PixelCoding::Grey8, PixelCoding::Bayer8,
                                     PixelCoding::Grey16, PixelCoding::Rgb24, PixelCoding::Bgr24}) {
        const int width = 8, height = 4;
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width) * height * bytesPerPixel(coding));
        for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<std::uint8_t>(40 + (k * 7) % 150);
        const cv::Mat decoded = decodeRawFrame(bytes.data(), bytes.size(), width, height, coding, FrameLayout::SideBySide);
        const cv::Mat before = decoded.clone();
        const auto* first = bytes.data();
        const auto* last = bytes.data() + bytes.size();
        EXPECT_TRUE(decoded.dataend <= first || decoded.datastart >= last) << toString(coding);
        std::fill(bytes.begin(), bytes.end(), 255);
        EXPECT_EQ(cv::norm(decoded, before, cv::NORM_INF), 0.0) << toString(coding);
    }
}

// The views straight from the bytes are decodeRawFrame then splitStereoFrame, pixel for pixel,
// for every coding, layout and order, on sizes where a half starts on a YUV pair and where it
// does not; a frame either refuses is refused by both with the same words.
TEST(RawFrame, TheViewsStraightFromTheBytesAreTheDecodedFramesViews) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> byte(0, 255);
    const PixelCoding codings[] = {PixelCoding::Yuyv, PixelCoding::Uyvy, PixelCoding::Rgb24, PixelCoding::Bgr24,
                                   PixelCoding::Grey8, PixelCoding::Grey16};
    const FrameLayout layouts[] = {FrameLayout::SideBySide, FrameLayout::TopBottom, FrameLayout::Interleaved16};
    const std::pair<int, int> sizes[] = {{16, 6}, {12, 4}, {10, 8}, {7, 6}, {8, 5}};
    int compared = 0;
    for (const PixelCoding coding : codings)
        for (const FrameLayout layout : layouts)
            for (const auto& [width, height] : sizes)
                for (const bool swap : {false, true}) {
                    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width) * height * bytesPerPixel(coding));
                    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
                    FrameFormat format;
                    format.layout = layout;
                    format.swap_views = swap;
                    const std::string what = std::string(toString(coding)) + " " + toString(layout) + " " +
                                             std::to_string(width) + "x" + std::to_string(height);
                    std::string expected_error, got_error;
                    std::pair<cv::Mat, cv::Mat> expected, got;
                    try {
                        expected = splitStereoFrame(
                            decodeRawFrame(bytes.data(), bytes.size(), width, height, coding, layout), format);
                    } catch (const std::exception& e) {
                        expected_error = e.what();
                    }
                    try {
                        got = decodeStereoFrame(bytes.data(), bytes.size(), width, height, coding, format);
                    } catch (const std::exception& e) {
                        got_error = e.what();
                    }
                    ASSERT_EQ(got_error, expected_error) << what;
                    if (!expected_error.empty()) continue;
                    for (const auto& [a, b] : {std::pair{got.first, expected.first}, std::pair{got.second, expected.second}}) {
                        ASSERT_EQ(a.size(), b.size()) << what;
                        ASSERT_EQ(a.type(), b.type()) << what;
                        EXPECT_TRUE(a.isContinuous()) << what;
                        EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << what;
                    }
                    ++compared;
                }
    EXPECT_GT(compared, 80);
    // Short, and with nothing in it: the same refusals.
    std::vector<std::uint8_t> short_frame(10, 0);
    for (const PixelCoding coding : {PixelCoding::Yuyv, PixelCoding::Rgb24}) {
        std::string a, b;
        try {
            splitStereoFrame(decodeRawFrame(short_frame.data(), short_frame.size(), 8, 4, coding, FrameLayout::SideBySide), {});
        } catch (const InputError& e) {
            a = e.what();
        }
        try {
            decodeStereoFrame(short_frame.data(), short_frame.size(), 8, 4, coding, {});
        } catch (const InputError& e) {
            b = e.what();
        }
        EXPECT_FALSE(a.empty());
        EXPECT_EQ(a, b);
    }
}

TEST(RawFrame, ShortFramesAreInputErrors) {
    std::vector<std::uint8_t> bytes(10, 0);
    try {
        decodeRawFrame(bytes.data(), bytes.size(), 4, 4, PixelCoding::Yuyv, FrameLayout::SideBySide);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("10 of 32"), std::string::npos) << e.what();
    }
    EXPECT_THROW(decodeRawFrame(nullptr, 0, 4, 4, PixelCoding::Grey8, FrameLayout::SideBySide), InputError);
    EXPECT_THROW(decodeRawFrame(bytes.data(), bytes.size(), 0, 4, PixelCoding::Grey8, FrameLayout::SideBySide), InputError);
}

}  // namespace
}  // namespace landsite
