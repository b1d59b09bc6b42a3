#pragma once
// Where the shared real data lives, and small synthetic pairs with a known disparity.
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "landsite/stereo/ImageFile.h"
#include "landsite/stereo/Pfm.h"
#include "landsite/stereo/StereoCalibration.h"

namespace landsite::test {

inline std::filesystem::path sharedData() { return std::filesystem::path(LANDSITE_SOURCE_DIR) / ".." / "shared" / "data"; }

inline std::filesystem::path middlebury(const std::string& scene) { return sharedData() / "middlebury" / scene; }

// A Middlebury scene as its folder holds it: the two views, the left view's true disparity, the
// mask of its pixels the right view also sees, and the calibration.
struct MiddleburyScene {
    cv::Mat left, right, truth, mask;  // BGR, BGR, CV_32F, 8-bit (255 seen by both, 128 occluded, 0 unknown)
    StereoCalibration calibration;
};

inline MiddleburyScene loadMiddlebury(const std::filesystem::path& dir) {
    MiddleburyScene m;
    m.left = readImageFile(dir / "im0.png");
    m.right = readImageFile(dir / "im1.png");
    m.truth = readPfm(dir / "disp0GT.pfm");
    m.mask = readGreyImageFile(dir / "mask0nocc.png");
    m.calibration = readStereoCalibration(dir / "calib.txt");
    return m;
}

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
