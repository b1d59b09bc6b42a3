#pragma once
// Dense disparity from a rectified pair with OpenCV's matchers, validated so that a pixel without a
// trustworthy match gets no disparity rather than a guess.
#include <string>

#include <opencv2/core.hpp>

namespace landsite {

enum class MatcherKind {
    Sgbm,  // semi-global matching (cv::StereoSGBM): the accurate default
    Bm,    // block matching with SAD (cv::StereoBM), the Bumblebee's eq. 14: the fast one
};
const char* toString(MatcherKind kind);

// The sigma of a matcher's disparity that the landing decision's noise model should take
// (AnalysisOptions::disparity_noise_px, docs/analysis.md). SGBM's subpixel estimate is biased
// toward whole pixels and its errors run in streaks (on the sim rig the map's deviations were 3.9
// times a 0.15 px model's): 0.3 px, the least that kept every sim-rig site of the evaluation
// truly clear (0.2 px let stones smoothed away at 4 m under a site). BM's 0.5 px is an assumption,
// not measured. Synthetic scenes (synth's noise_px) and the thesis's files keep 0.15.
double disparityNoisePx(MatcherKind kind);
MatcherKind parseMatcherKind(const std::string& text);  // "sgbm" | "bm"; throws OptionsError

// cv::StereoSGBM's path modes. Hh (8 paths, full cost volume) measured best on Middlebury
// (docs/accuracy.md); ThreeWay is the fast one and uses every core.
enum class SgbmMode { Sgbm, Hh, ThreeWay, Hh4 };
const char* toString(SgbmMode mode);
SgbmMode parseSgbmMode(const std::string& text);  // "sgbm" | "hh" | "3way" | "hh4"

// Which view's pixels the disparity map (and the cloud) is indexed by. The thesis's Bumblebee used
// the right camera as its reference.
enum class ReferenceView { Left, Right };
const char* toString(ReferenceView view);
ReferenceView parseReferenceView(const std::string& text);  // "left" | "right"

struct MatcherOptions {
    MatcherKind kind = MatcherKind::Sgbm;
    SgbmMode sgbm_mode = SgbmMode::Hh;
    int min_disparity = 0;
    // The search range, a multiple of 16; 0: automatic (the calibration's bound in a pipeline, else 64).
    int num_disparities = 0;
    int block_size = 0;         // odd; 0: the kind's tuned size (SGBM 3, BM 11, the Bumblebee's mask)
    int uniqueness_ratio = -1;  // percent margin of the best cost; -1: tuned (SGBM 5, BM 10)
    int texture_threshold = 10; // BM only: least texture in the block (the Bumblebee's texture validation)
    int speckle_window = 100;   // largest blob of disparity (pixels) removed as a speckle; 0: off
    int speckle_range = 2;      // disparity step (pixels) that separates blobs
    // Left-right consistency: both views' disparities are computed and a pixel is kept only when
    // the other view's disparity at its match agrees within this many pixels. < 0: off.
    double lr_tolerance = 1.0;
    // Pads both images on the side where the search runs off the image, so that the first
    // num_disparities columns are matched too (OpenCV leaves them empty); matches that fall
    // outside the other image are dropped afterwards.
    bool pad_border = true;
    // Plain areas: a pixel whose 15 x 15 neighbourhood in the reference view has less horizontal
    // texture than plain_texture (the RMS grey-level gradient per pixel; uncorrelated camera noise
    // of sigma s in each colour reads 0.41 s) and that lies more than plain_reach pixels from any
    // pixel with more gets no disparity. SGBM's smoothness fills such an area (a plain wall) with a
    // disparity carried in from its textured neighbours, which both views of the left-right check
    // agree on; BM's own texture check already leaves most of it empty. 0: off; -1: tuned (SGBM 1.5,
    // BM off), docs/accuracy.md.
    double plain_texture = -1;
    // Pixels: how far into a plain area a disparity is kept, so that plain strips narrower than
    // twice this (a gap between objects, a smooth patch of a surface) keep what SGBM gave them.
    double plain_reach = 30;

    int numDisparities() const { return num_disparities > 0 ? num_disparities : 64; }
    int blockSize() const;
    int uniquenessRatio() const;
    double plainTexture() const;
    // Throws OptionsError naming the first value out of range.
    void check() const;
};

class DisparityMatcher {
public:
    explicit DisparityMatcher(const MatcherOptions& options);

    // Disparity in pixels (CV_32F, x_left - x_right, subpixel) of every pixel of the reference
    // view, NaN where no validated match exists. `left` and `right` are rectified, of one size,
    // 8-bit grey or BGR (16-bit is scaled down). Throws InputError for mismatched or empty images.
    cv::Mat compute(const cv::Mat& left, const cv::Mat& right, ReferenceView reference) const;

    const MatcherOptions& options() const { return options_; }

private:
    MatcherOptions options_;
};

}  // namespace landsite
