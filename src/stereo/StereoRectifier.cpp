#include "landsite/stereo/StereoRectifier.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {
std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }
}  // namespace

StereoRectifier::StereoRectifier(StereoCalibration calibration, cv::Size size)
    : calibration_(std::move(calibration)), size_(size) {
    if (size.empty()) throw InputError("stereo pair: the images are empty");
    if (!calibration_.image_size.empty() && calibration_.image_size != size)
        throw InputError("the images are " + sizeText(size) + " but " +
                         (calibration_.source.empty() ? std::string("the calibration") : calibration_.source) +
                         " is for " + sizeText(calibration_.image_size));
    completeRectification(calibration_, size);
    if (!calibration_.needsRectification()) return;
    // Fixed-point maps make remap about twice as fast as float ones, for the same picture.
    cv::initUndistortRectifyMap(calibration_.M1, calibration_.D1, calibration_.R1, calibration_.P1, size, CV_16SC2,
                                left_map1_, left_map2_);
    cv::initUndistortRectifyMap(calibration_.M2, calibration_.D2, calibration_.R2, calibration_.P2, size, CV_16SC2,
                                right_map1_, right_map2_);
}

void StereoRectifier::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out, cv::Mat& right_out) const {
    if (left.size() != size_ || right.size() != size_)
        throw InputError("stereo pair: the images are " + sizeText(left.size()) + " and " + sizeText(right.size()) +
                         ", the rectification is for " + sizeText(size_));
    if (!calibration_.needsRectification()) {
        left_out = left;
        right_out = right;
        return;
    }
    cv::remap(left, left_out, left_map1_, left_map2_, cv::INTER_LINEAR);
    cv::remap(right, right_out, right_map1_, right_map2_, cv::INTER_LINEAR);
}

}  // namespace landsite
