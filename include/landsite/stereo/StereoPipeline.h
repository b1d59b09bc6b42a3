#pragma once
// A raw stereo pair in, a Scene out: rectify, match, validate, reproject, limit the depth. What the
// thesis's BumblebeeCamera::Capture did with Triclops, with OpenCV and any calibrated pair.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "landsite/core/Scene.h"
#include "landsite/stereo/DisparityMatcher.h"
#include "landsite/stereo/Reprojection.h"
#include "landsite/stereo/StereoCalibration.h"
#include "landsite/stereo/StereoRectifier.h"

namespace landsite {

struct StereoOptions {
    MatcherOptions matcher;
    ReferenceView reference = ReferenceView::Right;  // the thesis's reference camera
    double max_depth = 5.0;  // metres: farther points are dropped (the thesis's hard-coded limit)

    void check() const;  // throws OptionsError
};

// How long each stage of one pair took, in milliseconds.
struct StereoTimes {
    double rectify_ms = 0;
    double match_ms = 0;
    double reproject_ms = 0;
};

struct StereoResult {
    Scene scene;
    cv::Mat disparity;        // CV_32F pixels of the reference view, NaN where no validated match
    cv::Mat reference_image;  // the rectified reference view (as given: BGR or grey)
    ReprojectionCounts counts;  // what became of the matched pixels
    StereoTimes times;
};

class StereoPipeline {
public:
    // An automatic number of disparities (0) becomes the calibration's bound (ndisp), else 64.
    StereoPipeline(StereoCalibration calibration, StereoOptions options);

    // Processes one raw pair (rectified here if the calibration says so). Throws InputError for
    // empty images, images of different sizes or of a size the calibration is not for.
    StereoResult process(const cv::Mat& left, const cv::Mat& right, std::int64_t timestamp) const;

    const StereoOptions& options() const { return options_; }
    // The calibration with its rectification completed (after the first pair when it had only
    // the raw cameras and no image size).
    const StereoCalibration& calibration() const;
    RectifiedGeometry geometry(cv::Size size) const;

private:
    const StereoRectifier& rectifierFor(cv::Size size) const;

    StereoCalibration calibration_;
    StereoOptions options_;
    DisparityMatcher matcher_;
    mutable std::optional<StereoRectifier> rectifier_;  // built for the first pair's size
};

// The search range a calibration asks for: its ndisp rounded up to a multiple of 16, or `fallback`.
int disparitiesFor(const StereoCalibration& calibration, int fallback);

// A cloud with fewer points than this share of the reference view's pixels is not a picture of
// the ground but of a set-up gone wrong (a real pair gives 30 to 90 %): `landsite stereo` refuses
// to write it unless --allow-empty.
inline constexpr double kMinPointShare = 0.01;

// Why `result`'s cloud is that thin, for a person, naming the likely cause from what became of
// the matched pixels: no match at all (the image order, the disparity range), most beyond
// --max-depth (with the nearest of them), most at infinity (swapped images, the calibration's
// principal points), or too few matches. Empty when the cloud holds at least `min_share`.
std::string thinCloudReason(const StereoResult& result, const StereoOptions& options,
                            double min_share = kMinPointShare);

}  // namespace landsite
