#pragma once
// From a disparity map to the thesis's cloud: every point keeps the reference-view pixel it came
// from, its disparity and that pixel's colour.
#include <cstdint>

#include <opencv2/core.hpp>

#include "landsite/core/Scene.h"
#include "landsite/stereo/DisparityMatcher.h"
#include "landsite/stereo/StereoCalibration.h"

namespace landsite {

// Point.d holds the disparity in the Bumblebee's 16-bit units, 1/256 pixel (the high byte whole
// pixels, the low byte the fraction): the convention of synth's kDisparityUnitsPerPixel too. It is
// the disparity the depth follows, d + doffs (Z = f B / Point.d), so that every point's z d is the
// one f B the analysis reads its depth noise from: Middlebury's doffs of 53 px would otherwise make
// z d vary by half across a scene, and the noise fall back to an assumed camera's.
inline constexpr double kPointDisparityUnits = 256.0;

// The reference view's image as a Scene image: 8-bit RGB (grey is repeated in the three channels,
// 16-bit input keeps its depth).
Image toSceneImage(const cv::Mat& bgr_or_grey);

// What became of the reference view's matched pixels: what a thin cloud is told by
// (thinCloudReason in StereoPipeline.h).
struct ReprojectionCounts {
    std::size_t matched = 0;           // pixels with a valid disparity
    std::size_t at_infinity = 0;       // d + doffs <= 0: at or beyond infinity
    std::size_t beyond_max_depth = 0;  // farther than max_depth
    double nearest_beyond_m = 0;       // the nearest of those (0: none)
};

// Points of every valid disparity (CV_32F, NaN invalid) of the `reference` view whose depth is
// positive and at most `max_depth` metres. Coordinates are metres in that view's rectified camera
// frame (x right, y down, z forward): X = (j - cx) Z / f, Y = (i - cy) Z / f, Z = f B / (d + doffs).
// `counts`, when given, says what became of the matched pixels.
Scene reprojectDisparity(const cv::Mat& disparity, const cv::Mat& reference_image, const RectifiedGeometry& geometry,
                         ReferenceView reference, double max_depth, std::int64_t timestamp,
                         ReprojectionCounts* counts = nullptr);

}  // namespace landsite
