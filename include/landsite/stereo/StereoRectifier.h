#pragma once
// Undistorts and rectifies raw pairs with the maps of one calibration, built once per image size.
#include <opencv2/core.hpp>

#include "landsite/stereo/StereoCalibration.h"

namespace landsite {

class StereoRectifier {
public:
    // Completes the calibration's rectification for `size` when it has only the raw cameras.
    // Throws InputError when the calibration is for another size.
    StereoRectifier(StereoCalibration calibration, cv::Size size);

    // Rectified copies of a raw pair (the pair itself when the calibration needs no rectification).
    void rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out, cv::Mat& right_out) const;

    const StereoCalibration& calibration() const { return calibration_; }
    cv::Size size() const { return size_; }

private:
    StereoCalibration calibration_;
    cv::Size size_;
    cv::Mat left_map1_, left_map2_, right_map1_, right_map2_;
};

}  // namespace landsite
