#include "landsite/stereo/DisparityMatcher.h"

#include <cmath>
#include <exception>
#include <thread>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

cv::Ptr<cv::StereoMatcher> makeMatcher(const MatcherOptions& o, int channels) {
    const int block = o.blockSize();
    if (o.kind == MatcherKind::Bm) {
        auto bm = cv::StereoBM::create(o.num_disparities, block);
        bm->setMinDisparity(o.min_disparity);
        bm->setTextureThreshold(o.texture_threshold);
        bm->setUniquenessRatio(o.uniquenessRatio());
        bm->setSpeckleWindowSize(o.speckle_window);
        bm->setSpeckleRange(o.speckle_range);
        bm->setDisp12MaxDiff(1);
        bm->setPreFilterCap(31);
        return bm;
    }
    int mode = cv::StereoSGBM::MODE_HH;
    switch (o.sgbm_mode) {
        case SgbmMode::Sgbm: mode = cv::StereoSGBM::MODE_SGBM; break;
        case SgbmMode::Hh: mode = cv::StereoSGBM::MODE_HH; break;
        case SgbmMode::ThreeWay: mode = cv::StereoSGBM::MODE_SGBM_3WAY; break;
        case SgbmMode::Hh4: mode = cv::StereoSGBM::MODE_HH4; break;
    }
    // The smoothness penalties that OpenCV's stereo_match sample uses, scaled by the block area.
    const int area = channels * block * block;
    return cv::StereoSGBM::create(o.min_disparity, o.num_disparities, block, 8 * area, 32 * area,
                                  /*disp12MaxDiff=*/1, /*preFilterCap=*/63, o.uniquenessRatio(),
                                  o.speckle_window, o.speckle_range, mode);
}

cv::Mat toEightBit(const cv::Mat& image, MatcherKind kind) {
    cv::Mat out = image;
    if (out.depth() == CV_16U) out.convertTo(out, CV_8U, 1.0 / 257.0);
    else if (out.depth() != CV_8U) out.convertTo(out, CV_8U);
    if (out.channels() == 4) cv::cvtColor(out, out, cv::COLOR_BGRA2BGR);
    // BM works on grey only; SGBM sums its cost over the colour channels.
    if (kind == MatcherKind::Bm && out.channels() == 3) cv::cvtColor(out, out, cv::COLOR_BGR2GRAY);
    return out;
}

// Disparity of `reference` against `other`, where other's match of reference column x lies at
// column x - d (the left view's convention). Returns CV_32F pixels, NaN where invalid.
cv::Mat matchLeftwards(const MatcherOptions& o, const cv::Mat& reference, const cv::Mat& other) {
    const int pad = o.pad_border ? o.min_disparity + o.num_disparities : 0;
    cv::Mat a = reference, b = other;
    if (pad > 0) {
        cv::copyMakeBorder(reference, a, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
        cv::copyMakeBorder(other, b, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    }
    cv::Mat fixed;
    makeMatcher(o, reference.channels())->compute(a, b, fixed);
    if (pad > 0) fixed = fixed.colRange(pad, fixed.cols);

    cv::Mat disparity(reference.size(), CV_32F);
    constexpr float kScale = static_cast<float>(int{cv::StereoMatcher::DISP_SCALE});
    const int invalid_below = o.min_disparity * int{cv::StereoMatcher::DISP_SCALE};
    for (int r = 0; r < fixed.rows; ++r) {
        const auto* in = fixed.ptr<short>(r);
        auto* out = disparity.ptr<float>(r);
        for (int c = 0; c < fixed.cols; ++c) {
            const float d = static_cast<float>(in[c]) / kScale;
            // A match must lie inside the other image: the padding only lets the search start.
            out[c] = (in[c] < invalid_below || c - d < 0.0f) ? NAN : d;
        }
    }
    return disparity;
}

cv::Mat flipped(const cv::Mat& m) {
    cv::Mat f;
    cv::flip(m, f, 1);
    return f;
}

// The right view's disparity: flipping both images turns the right view into a left one.
cv::Mat matchRightView(const MatcherOptions& o, const cv::Mat& left, const cv::Mat& right) {
    return flipped(matchLeftwards(o, flipped(right), flipped(left)));
}

// Keeps reference pixels whose match in the other view points back within `tolerance`.
// `direction` is -1 when the match lies at x - d (left reference), +1 at x + d (right reference).
void keepConsistent(cv::Mat& reference, const cv::Mat& other, int direction, double tolerance) {
    for (int r = 0; r < reference.rows; ++r) {
        auto* ref = reference.ptr<float>(r);
        const auto* oth = other.ptr<float>(r);
        for (int c = 0; c < reference.cols; ++c) {
            const float d = ref[c];
            if (std::isnan(d)) continue;
            const int x = static_cast<int>(std::lround(c + direction * d));
            if (x < 0 || x >= reference.cols || std::isnan(oth[x]) || std::abs(oth[x] - d) > tolerance) ref[c] = NAN;
        }
    }
}

// The neighbourhood over which a pixel's texture is judged: wide enough that faint but real
// texture (a smooth surface of Middlebury's scenes) adds up above camera noise, which a 5 x 5 block
// did not (docs/accuracy.md, "plain check").
constexpr int kTextureWindow = 15;

// Per pixel, the RMS of the horizontal grey gradient over the texture window: what a match along
// the row has to lock on to. Uncorrelated noise of sigma s in each of three colours reads 0.41 s.
cv::Mat horizontalTexture(const cv::Mat& image) {
    cv::Mat grey = image;
    if (grey.channels() == 3) cv::cvtColor(grey, grey, cv::COLOR_BGR2GRAY);
    cv::Mat gradient;
    cv::Sobel(grey, gradient, CV_32F, 1, 0, 1, 0.5);  // central difference, halved: a ramp of 1 per pixel reads 1
    cv::Mat energy;
    cv::boxFilter(gradient.mul(gradient), energy, CV_32F, cv::Size(kTextureWindow, kTextureWindow));
    cv::sqrt(energy, energy);
    return energy;
}

// Drops the disparities of pixels farther than `reach` from any pixel with `min_texture`: there
// the disparity is SGBM's smoothness carrying in a neighbour's, not a match. Plain strips
// narrower than twice the reach (a gap between textured objects, a surface's smooth patch) keep
// theirs: there what is carried in usually lies on the surfaces around them.
void dropPlainAreas(cv::Mat& disparity, const cv::Mat& reference, double min_texture, double reach) {
    const cv::Mat plain = horizontalTexture(reference) < min_texture;  // 255 plain, 0 textured
    cv::Mat distance;  // to the nearest textured pixel
    cv::distanceTransform(plain, distance, cv::DIST_L2, cv::DIST_MASK_5);
    disparity.setTo(NAN, distance > reach);
}

}  // namespace

const char* toString(MatcherKind kind) { return kind == MatcherKind::Bm ? "bm" : "sgbm"; }

double disparityNoisePx(MatcherKind kind) { return kind == MatcherKind::Bm ? 0.5 : 0.3; }

MatcherKind parseMatcherKind(const std::string& text) {
    if (text == "sgbm") return MatcherKind::Sgbm;
    if (text == "bm") return MatcherKind::Bm;
    throw OptionsError("--matcher must be sgbm or bm, not '" + text + "'");
}

const char* toString(SgbmMode mode) {
    switch (mode) {
        case SgbmMode::Sgbm: return "sgbm";
        case SgbmMode::Hh: return "hh";
        case SgbmMode::ThreeWay: return "3way";
        case SgbmMode::Hh4: return "hh4";
    }
    return "hh";
}

SgbmMode parseSgbmMode(const std::string& text) {
    if (text == "sgbm") return SgbmMode::Sgbm;
    if (text == "hh") return SgbmMode::Hh;
    if (text == "3way") return SgbmMode::ThreeWay;
    if (text == "hh4") return SgbmMode::Hh4;
    throw OptionsError("--sgbm-mode must be sgbm, hh, 3way or hh4, not '" + text + "'");
}

const char* toString(ReferenceView view) { return view == ReferenceView::Left ? "left" : "right"; }

ReferenceView parseReferenceView(const std::string& text) {
    if (text == "left") return ReferenceView::Left;
    if (text == "right") return ReferenceView::Right;
    throw OptionsError("--reference must be left or right, not '" + text + "'");
}

int MatcherOptions::blockSize() const {
    if (block_size > 0) return block_size;
    return kind == MatcherKind::Bm ? 11 : 3;
}

int MatcherOptions::uniquenessRatio() const {
    if (uniqueness_ratio >= 0) return uniqueness_ratio;
    return kind == MatcherKind::Bm ? 10 : 5;
}

double MatcherOptions::plainTexture() const {
    if (plain_texture >= 0) return plain_texture;
    return kind == MatcherKind::Bm ? 0.0 : 1.5;
}

void MatcherOptions::check() const {
    if (num_disparities != 0 && (num_disparities < 16 || num_disparities % 16 != 0 || num_disparities > 1024))
        throw OptionsError("--num-disparities must be a multiple of 16 from 16 to 1024, not " +
                           std::to_string(num_disparities));
    if (min_disparity < -1024 || min_disparity > 1024)
        throw OptionsError("--min-disparity must be within -1024..1024");
    const int block = blockSize();
    if (block < 1 || block % 2 == 0 || block > 51)
        throw OptionsError("--block: the block size must be odd, 1 to 51, not " + std::to_string(block));
    if (kind == MatcherKind::Bm && block < 5)
        throw OptionsError("--block: the BM block size must be at least 5, not " + std::to_string(block));
    if (uniqueness_ratio > 100) throw OptionsError("--uniqueness must be 0 to 100 percent");
    if (texture_threshold < 0) throw OptionsError("--texture must not be negative");
    if (speckle_window < 0) throw OptionsError("--speckle-window must not be negative");
    if (speckle_range < 0) throw OptionsError("--speckle-range must not be negative");
    if (std::isnan(lr_tolerance)) throw OptionsError("--lr-tolerance must be a number");
    if (!std::isfinite(plain_texture) || (plain_texture < 0 && plain_texture != -1))
        throw OptionsError("--plain-texture must be 0 (off), a positive grey level, or -1 (tuned)");
    if (!(plain_reach >= 0) || !std::isfinite(plain_reach))
        throw OptionsError("--plain-reach must be a non-negative number of pixels");
}

DisparityMatcher::DisparityMatcher(const MatcherOptions& options) : options_(options) {
    options_.check();
    options_.num_disparities = options_.numDisparities();
}

cv::Mat DisparityMatcher::compute(const cv::Mat& left_in, const cv::Mat& right_in, ReferenceView reference) const {
    if (left_in.empty() || right_in.empty()) throw InputError("stereo pair: an image is empty");
    if (left_in.size() != right_in.size())
        throw InputError("stereo pair: the left image is " + std::to_string(left_in.cols) + "x" +
                         std::to_string(left_in.rows) + " but the right is " + std::to_string(right_in.cols) +
                         "x" + std::to_string(right_in.rows));
    // OpenCV's matchers assert (a raw "SADWindowSize must be ..." line) on a pair smaller than
    // the block; the user gets the reason in landsite's words instead.
    const int block = options_.blockSize();
    if (left_in.cols <= block || left_in.rows <= block)
        throw InputError("stereo pair: the images are " + std::to_string(left_in.cols) + "x" +
                         std::to_string(left_in.rows) + ", not larger than the " + std::to_string(block) +
                         "-pixel block (--block)");
    cv::Mat left = toEightBit(left_in, options_.kind);
    cv::Mat right = toEightBit(right_in, options_.kind);
    if (left.channels() != right.channels()) {
        if (left.channels() == 3) cv::cvtColor(left, left, cv::COLOR_BGR2GRAY);
        if (right.channels() == 3) cv::cvtColor(right, right, cv::COLOR_BGR2GRAY);
    }

    const bool want_left = reference == ReferenceView::Left || options_.lr_tolerance >= 0;
    const bool want_right = reference == ReferenceView::Right || options_.lr_tolerance >= 0;
    cv::Mat left_disparity, right_disparity;
    if (want_left && want_right) {
        // The two views' matchings are independent; on a two-core machine they overlap well.
        std::exception_ptr failure;
        std::thread other([&] {
            try {
                right_disparity = matchRightView(options_, left, right);
            } catch (...) {
                failure = std::current_exception();
            }
        });
        try {
            left_disparity = matchLeftwards(options_, left, right);
        } catch (...) {
            other.join();
            throw;
        }
        other.join();
        if (failure) std::rethrow_exception(failure);
    } else if (want_left) {
        left_disparity = matchLeftwards(options_, left, right);
    } else {
        right_disparity = matchRightView(options_, left, right);
    }

    const bool left_reference = reference == ReferenceView::Left;
    cv::Mat& disparity = left_reference ? left_disparity : right_disparity;
    if (options_.lr_tolerance >= 0)
        keepConsistent(disparity, left_reference ? right_disparity : left_disparity, left_reference ? -1 : +1,
                       options_.lr_tolerance);
    if (options_.plainTexture() > 0)
        dropPlainAreas(disparity, left_reference ? left : right, options_.plainTexture(), options_.plain_reach);
    return disparity;
}

}  // namespace landsite
