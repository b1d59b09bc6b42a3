#include "landsite/stereo/StereoPipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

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
                                      options_.reference, options_.max_depth, timestamp, &result.counts);
    result.times.reproject_ms = millisecondsSince(start);
    return result;
}

std::string thinCloudReason(const StereoResult& result, const StereoOptions& options, double min_share) {
    const Scene& scene = result.scene;
    const std::size_t pixels = static_cast<std::size_t>(std::max(0, scene.width())) * std::max(0, scene.height());
    if (pixels == 0 || static_cast<double>(scene.points.size()) >= min_share * static_cast<double>(pixels)) return "";
    const ReprojectionCounts& c = result.counts;
    auto percent = [](std::size_t part, std::size_t whole) {
        char text[32];
        std::snprintf(text, sizeof text, "%.0f %%", whole ? 100.0 * static_cast<double>(part) / whole : 0.0);
        return std::string(text);
    };
    char head[160];
    std::snprintf(head, sizeof head, "%zu points from a %dx%d view (%.1f %% of its pixels, under the %.0f %% a cloud of "
                  "the ground gives): ", scene.points.size(), scene.width(), scene.height(),
                  100.0 * static_cast<double>(scene.points.size()) / pixels, 100.0 * min_share);
    std::string why;
    if (c.matched == 0) {
        why = "no pixel was matched; the images may be in the wrong order (left first), or the disparity range (--num-"
              "disparities " + std::to_string(options.matcher.num_disparities) + ", --min-disparity " +
              std::to_string(options.matcher.min_disparity) + ") may miss the scene's";
    } else if (2 * c.beyond_max_depth >= c.matched) {
        char text[160];
        std::snprintf(text, sizeof text, "%s of the matched pixels lie beyond --max-depth %g m (the nearest at %.2f m); "
                      "raise --max-depth", percent(c.beyond_max_depth, c.matched).c_str(), options.max_depth,
                      c.nearest_beyond_m);
        why = text;
    } else if (2 * c.at_infinity >= c.matched) {
        why = percent(c.at_infinity, c.matched) + " of the matched pixels are at or beyond infinity (disparity + doffs "
              "<= 0); the images may be swapped (left first), or the calibration's principal points wrong";
    } else {
        why = "only " + percent(c.matched, pixels) + " of the pixels were matched; check the disparity range "
              "(--num-disparities, --min-disparity), the calibration and the image order";
    }
    return head + why;
}

}  // namespace landsite
