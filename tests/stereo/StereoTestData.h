#pragma once
// Where the shared real data lives, and small synthetic pairs with a known disparity.
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace landsite::test {

inline std::filesystem::path sharedData() { return std::filesystem::path(LANDSITE_SOURCE_DIR) / ".." / "shared" / "data"; }

inline std::filesystem::path middlebury(const std::string& scene) { return sharedData() / "middlebury" / scene; }

// Skips the test (saying why) when the shared data is not on this machine.
#define LANDSITE_REQUIRE_DATA(path)                                                        \
    do {                                                                                   \
        if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared data at " << (path); \
    } while (0)

// Blurred random noise: texture that block matching locks on to.
inline cv::Mat noiseTexture(cv::Size size, unsigned seed) {
    cv::Mat noise(size, CV_8U);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(noise, noise, cv::Size(3, 3), 0.8);
    return noise;
}

// A rectified pair of a fronto-parallel plane: the right image is the left shifted by `d` pixels
// (x_right = x_left - d), both cut from one wider texture.
inline std::pair<cv::Mat, cv::Mat> shiftedPair(cv::Size size, int d, unsigned seed) {
    const cv::Mat wide = noiseTexture(cv::Size(size.width + d, size.height), seed);
    cv::Mat left = wide.colRange(0, size.width).clone();
    cv::Mat right = wide.colRange(d, d + size.width).clone();
    return {left, right};
}

}  // namespace landsite::test
