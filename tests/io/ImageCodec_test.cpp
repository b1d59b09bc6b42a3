// PNG out and images in through stb, checked against OpenCV's own codecs (which the tests may load).
#include "landsite/io/ImageCodec.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::vector<std::uint8_t> ramp(int w, int h, int channels) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * channels);
    for (std::size_t k = 0; k < px.size(); ++k) px[k] = static_cast<std::uint8_t>((k * 37) % 251);
    return px;
}

TEST(ImageCodec, PngRoundTripsAndOpenCvReadsIt) {
    for (const int channels : {1, 3}) {
        const std::vector<std::uint8_t> px = ramp(7, 5, channels);
        const std::string png = encodePng(px.data(), 7, 5, channels);
        const DecodedImage back = decodeImage(reinterpret_cast<const std::uint8_t*>(png.data()), png.size(), "png");
        EXPECT_EQ(back.width, 7);
        EXPECT_EQ(back.height, 5);
        EXPECT_EQ(back.channels, channels);
        EXPECT_EQ(back.bits, 8);
        EXPECT_EQ(back.bytes, px);
        const cv::Mat theirs =
            cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8U, const_cast<char*>(png.data())), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(theirs.channels(), channels);
        // OpenCV's order is BGR: the first pixel's red is its third sample.
        EXPECT_EQ(theirs.data[channels == 3 ? 2 : 0], px[0]);
    }
}

TEST(ImageCodec, ABottomFirstBufferIsEncodedTopFirst) {
    // 3 channels, 6 x 9: rows of odd length and every filter stb_image_write tries.
    const int w = 6, h = 9, row = w * 3;
    const std::vector<std::uint8_t> top_first = ramp(w, h, 3);
    std::vector<std::uint8_t> bottom_first(top_first.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(top_first.begin() + y * row, row, bottom_first.begin() + (h - 1 - y) * row);
    const std::string png = encodePng(bottom_first.data(), w, h, 3, RowOrder::BottomFirst);
    EXPECT_EQ(png, encodePng(top_first.data(), w, h, 3)) << "the same file either way";
    const DecodedImage back = decodeImage(reinterpret_cast<const std::uint8_t*>(png.data()), png.size(), "png");
    EXPECT_EQ(back.bytes, top_first);
}

TEST(ImageCodec, SixteenBitPngsKeepTheirDepth) {
    const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "landsite-wide.png";
    cv::Mat wide(3, 4, CV_16U);
    for (int k = 0; k < 12; ++k) wide.at<std::uint16_t>(k / 4, k % 4) = static_cast<std::uint16_t>(5000 * k + 7);
    ASSERT_TRUE(cv::imwrite(file.string(), wide));
    const DecodedImage d = decodeImageFile(file);
    EXPECT_EQ(d.bits, 16);
    EXPECT_EQ(d.channels, 1);
    ASSERT_EQ(d.words.size(), 12u);
    EXPECT_EQ(d.words[11], 5000 * 11 + 7);
    std::filesystem::remove(file);
}

TEST(ImageCodec, WhatIsNoImageIsAnInputError) {
    const std::filesystem::path dir(::testing::TempDir());
    const std::filesystem::path junk = dir / "landsite-junk.png";
    std::ofstream(junk) << "not an image";
    EXPECT_THROW(decodeImageFile(junk), InputError);
    EXPECT_THROW(decodeImageFile(dir / "landsite-missing.png"), InputError);
    EXPECT_THROW(decodeImageFile(dir), InputError);
    EXPECT_THROW(decodeImage(nullptr, 0, "nothing"), InputError);
    const std::uint8_t px[3] = {1, 2, 3};
    EXPECT_THROW(encodePng(px, 0, 1, 3), InputError);
    EXPECT_THROW(encodePng(px, 1, 1, 5), InputError);
    try {
        decodeImageFile(junk);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(junk.string()), std::string::npos) << e.what();
    }
    std::filesystem::remove(junk);
}

}  // namespace
}  // namespace landsite
