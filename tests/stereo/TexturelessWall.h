#pragma once
// A Middlebury scene with half of it made a plain wall: the case of issue 11, item 5 (a training
// scene whose half is a plain wall, where SGBM's smoothness spreads the shelves' depths onto it),
// built from the shared scenes so that the geometry stays exact.
//
// The wall covers one half of the left view and stands behind everything next to it: at the
// scene's smallest true disparity where it meets the other half, nearer by `slant` a column
// outwards. Its colour is the replaced half's mean with a gentle shading, and each view adds its
// own camera noise. The right view shows the wall where a wall pixel lands (x - d) and no nearer
// pixel of the other half does; elsewhere it keeps the scene's own pixels (where no left pixel
// lands either, what the right camera alone saw of the old scene). Wall pixels hidden in the right
// view by a nearer one, and scene pixels the wall now hides, are marked occluded.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/core.hpp>

#include "StereoTestData.h"

namespace landsite::test {

// The scene with its wall: the views, truth and mask are the wall's.
struct WallScene : MiddleburyScene {
    cv::Mat wall;              // 8-bit, 255 on the left view's wall pixels
    float wall_disparity = 0;  // where the wall meets the other half
};

enum class WallSide { LeftHalf, RightHalf };

struct WallLook {
    double noise_sigma = 1.0;  // grey levels, each view its own
    double shading = 8.0;      // grey levels of a smooth ramp across the wall (lighting falls off)
    // Grey levels (sigma) of the paint's own faint grain, the same in both views, which a matcher
    // may half lock on to (0.3 to 0.6: SGBM finds most of the wall; 1.5: all of it).
    double grain = 0;
    // Pixels of disparity per column away from the middle: the wall turns from the camera, nearest
    // at the image's edge, as a room's side wall does. 0: fronto-parallel (SGBM's easy case).
    double slant = 0.05;
    unsigned seed = 1;
};

inline WallScene plainWallScene(const std::filesystem::path& dir, WallSide side, const WallLook& look = {}) {
    WallScene s;
    static_cast<MiddleburyScene&>(s) = loadMiddlebury(dir);
    const int rows = s.left.rows, cols = s.left.cols, half = cols / 2;
    s.wall = cv::Mat(s.left.size(), CV_8U, cv::Scalar(0));
    if (side == WallSide::LeftHalf) s.wall.colRange(0, half).setTo(255);
    else s.wall.colRange(half, cols).setTo(255);

    float farthest = std::numeric_limits<float>::max();
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const float t = s.truth.at<float>(r, c);
            if (std::isfinite(t) && s.mask.at<std::uint8_t>(r, c) > 0) farthest = std::min(farthest, t);
        }
    s.wall_disparity = farthest;
    const cv::Scalar colour = cv::mean(s.left, s.wall);
    // The wall's brightness at left column x (continuous, so the right view samples it at x + d).
    auto shade = [&](double x, int r) {
        return look.shading * (0.6 * x / cols + 0.4 * static_cast<double>(r) / rows);
    };

    // The nearest disparity of the scene's own (not wall) pixels landing on each right pixel.
    cv::Mat nearest(s.left.size(), CV_32F, cv::Scalar(-1));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const float t = s.truth.at<float>(r, c);
            if (s.wall.at<std::uint8_t>(r, c) || !std::isfinite(t)) continue;
            for (const int x : {static_cast<int>(std::floor(c - t)), static_cast<int>(std::ceil(c - t))})
                if (x >= 0 && x < cols) nearest.at<float>(r, x) = std::max(nearest.at<float>(r, x), t);
        }

    cv::RNG rng(look.seed);
    cv::Mat grain(s.left.size(), CV_32F);
    rng.fill(grain, cv::RNG::NORMAL, 0, 1);
    cv::GaussianBlur(grain, grain, cv::Size(0, 0), 1.5);
    cv::Scalar mean, sigma;
    cv::meanStdDev(grain, mean, sigma);
    grain *= look.grain / std::max(sigma[0], 1e-9);
    auto grainAt = [&](double x, int r) {  // linear between the grain's columns
        const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, cols - 1), x1 = std::min(x0 + 1, cols - 1);
        const double f = std::clamp(x - x0, 0.0, 1.0);
        return (1 - f) * grain.at<float>(r, x0) + f * grain.at<float>(r, x1);
    };
    const double d0 = s.wall_disparity, slant = look.slant;
    const bool on_left = side == WallSide::LeftHalf;
    auto wallDisparity = [&](double c) { return d0 + slant * std::abs(c - half); };
    // The left column whose wall point lands on right column x (x = c - d(c), solved for c).
    auto wallColumnOf = [&](double x) {
        return on_left ? (x + d0 + slant * half) / (1 + slant) : (x + d0 - slant * half) / (1 - slant);
    };
    cv::Mat wall_landing(s.left.size(), CV_32F, cv::Scalar(-1));  // the wall's disparity on each right pixel
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            if (!s.wall.at<std::uint8_t>(r, c)) continue;
            auto& px = s.left.at<cv::Vec3b>(r, c);
            for (int k = 0; k < 3; ++k)
                px[k] = cv::saturate_cast<std::uint8_t>(colour[k] + shade(c, r) + grainAt(c, r) + rng.gaussian(look.noise_sigma));
            const double d = wallDisparity(c);
            s.truth.at<float>(r, c) = static_cast<float>(d);
            const int x = static_cast<int>(std::lround(c - d));
            const bool hidden = x < 0 || nearest.at<float>(r, x) > d;
            s.mask.at<std::uint8_t>(r, c) = hidden ? 128 : 255;
        }
        // The right view's wall: every right pixel whose left match (x + d) is a wall pixel and that
        // no nearer pixel covers.
        for (int x = 0; x < cols; ++x) {
            const double xl = wallColumnOf(x), d = wallDisparity(xl);
            const int cl = static_cast<int>(std::lround(xl));
            if (cl < 0 || cl >= cols || !s.wall.at<std::uint8_t>(r, cl) || nearest.at<float>(r, x) > d) continue;
            wall_landing.at<float>(r, x) = static_cast<float>(d);
            auto& px = s.right.at<cv::Vec3b>(r, x);
            for (int k = 0; k < 3; ++k)
                px[k] = cv::saturate_cast<std::uint8_t>(colour[k] + shade(xl, r) + grainAt(xl, r) + rng.gaussian(look.noise_sigma));
        }
    }
    // The scene's own pixels that the wall now hides from the right view.
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const float t = s.truth.at<float>(r, c);
            if (s.wall.at<std::uint8_t>(r, c) || !std::isfinite(t)) continue;
            const int x = static_cast<int>(std::lround(c - t));
            if (x >= 0 && x < cols && wall_landing.at<float>(r, x) > t && s.mask.at<std::uint8_t>(r, c) == 255)
                s.mask.at<std::uint8_t>(r, c) = 128;
        }
    return s;
}

}  // namespace landsite::test
