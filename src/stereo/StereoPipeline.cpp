#include "landsite/stereo/StereoPipeline.h"

#include <chrono>
#include <cmath>

#include "landsite/core/Error.h"
#include "landsite/core/Timing.h"
#include "landsite/stereo/Reprojection.h"

namespace landsite {
namespace {

StereoOptions withCalibrationRange(StereoOptions o, const StereoCalibration& c) {
    if (o.matcher.num_disparities == 0) o.matcher.num_disparities = disparitiesFor(c, 64);
    return o;
}

}  // namespace

void StereoOptions::check() const {
    matcher.check();
    if (!(max_depth > 0) || !std::isfinite(max_depth))
        throw OptionsError("maximum depth must be a positive number of metres");
}

int disparitiesFor(const StereoCalibration& c, int fallback) {
    if (c.num_disparities <= 0) return fallback;
    return (c.num_disparities + 15) / 16 * 16;
}

StereoPipeline::StereoPipeline(StereoCalibration calibration, StereoOptions options)
    : calibration_(std::move(calibration)),
      options_(withCalibrationRange(options, calibration_)),
      matcher_((options_.check(), options_.matcher)) {
    if (!calibration_.needsRectification()) (void)calibration_.geometry();  // a bad P1 P2 fails now
    // The rectification maps wait for the first pair: built at the size a calibration claims, they
    // would cost whatever memory a wrong file asks for (30000x30000: 7 GB) before the images show
    // it is wrong.
}

const StereoRectifier& StereoPipeline::rectifierFor(cv::Size size) const {
    if (!rectifier_) rectifier_.emplace(calibration_, size);
    return *rectifier_;
}

const StereoCalibration& StereoPipeline::calibration() const {
    return rectifier_ ? rectifier_->calibration() : calibration_;
}

RectifiedGeometry StereoPipeline::geometry(cv::Size size) const { return rectifierFor(size).calibration().geometry(); }

StereoResult StereoPipeline::process(const cv::Mat& left, const cv::Mat& right, std::int64_t timestamp) const {
    if (left.empty() || right.empty()) throw InputError("stereo pair: an image is empty");
    if (left.size() != right.size())
        throw InputError("stereo pair: the left image is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                         " but the right is " + std::to_string(right.cols) + "x" + std::to_string(right.rows));
    StereoResult result;
    auto start = std::chrono::steady_clock::now();
    const StereoRectifier& rectifier = rectifierFor(left.size());
    cv::Mat left_rect, right_rect;
    rectifier.rectify(left, right, left_rect, right_rect);
    result.times.rectify_ms = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    result.disparity = matcher_.compute(left_rect, right_rect, options_.reference);
    result.times.match_ms = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    result.reference_image = options_.reference == ReferenceView::Left ? left_rect : right_rect;
    result.scene = reprojectDisparity(result.disparity, result.reference_image, rectifier.calibration().geometry(),
                                      options_.reference, options_.max_depth, timestamp);
    result.times.reproject_ms = millisecondsSince(start);
    return result;
}

}  // namespace landsite
