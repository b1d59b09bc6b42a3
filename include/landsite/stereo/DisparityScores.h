#pragma once
// How close a disparity map is to ground truth, by the Middlebury evaluation's measures.
#include <opencv2/core.hpp>

#include "landsite/stereo/StereoCalibration.h"

namespace landsite {

struct DisparityScores {
    int evaluated = 0;          // non-occluded pixels with finite ground truth
    double bad_half = 0;        // share (0..1) of them off by more than 0.5 px, or without an estimate
    double bad_1 = 0;           // ... more than 1 px
    double bad_2 = 0;           // ... more than 2 px
    double mae = 0;             // mean absolute error in pixels over the pixels that have an estimate
    double coverage = 0;        // share of evaluated pixels with an estimate
    double depth_within_5 = 0;  // share of evaluated pixels whose point lies within 5% of the true depth
    // Of all estimates on pixels with ground truth (occluded ones too), the share whose depth is
    // more than 5% off: the points a matcher invented.
    double wrong_points = 0;
};

// `estimate` and `truth` are CV_32F pixels of the left view (NaN or inf: none); `mask` 8-bit, 255
// for non-occluded pixels, 128 occluded, 0 no ground truth. Throws InputError for mismatched sizes.
DisparityScores scoreDisparity(const cv::Mat& estimate, const cv::Mat& truth, const cv::Mat& mask,
                               const RectifiedGeometry& geometry);

}  // namespace landsite
