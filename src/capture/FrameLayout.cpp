#include "landsite/capture/FrameLayout.h"

#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

}  // namespace

const char* toString(FrameLayout layout) {
    switch (layout) {
        case FrameLayout::SideBySide: return "sbs";
        case FrameLayout::TopBottom: return "tb";
        case FrameLayout::Interleaved16: return "interleaved16";
    }
    return "sbs";
}

FrameLayout parseFrameLayout(const std::string& text) {
    if (text == "sbs" || text == "side-by-side") return FrameLayout::SideBySide;
    if (text == "tb" || text == "top-bottom") return FrameLayout::TopBottom;
    if (text == "interleaved16" || text == "interleaved") return FrameLayout::Interleaved16;
    throw OptionsError("frame layout must be sbs, tb or interleaved16, not '" + text + "'");
}

const char* toString(BayerPattern pattern) {
    switch (pattern) {
        case BayerPattern::None: return "none";
        case BayerPattern::Rggb: return "rggb";
        case BayerPattern::Bggr: return "bggr";
        case BayerPattern::Grbg: return "grbg";
        case BayerPattern::Gbrg: return "gbrg";
    }
    return "none";
}

BayerPattern parseBayerPattern(const std::string& text) {
    if (text == "none") return BayerPattern::None;
    if (text == "rggb") return BayerPattern::Rggb;
    if (text == "bggr") return BayerPattern::Bggr;
    if (text == "grbg") return BayerPattern::Grbg;
    if (text == "gbrg") return BayerPattern::Gbrg;
    throw OptionsError("Bayer pattern must be none, rggb, bggr, grbg or gbrg, not '" + text + "'");
}

BayerPattern shiftedPattern(BayerPattern pattern, int dx, int dy) {
    if (pattern == BayerPattern::None) return pattern;
    // Each pattern as its 2x2 block; a shift by an odd count swaps the block's columns or rows.
    static const char* blocks[] = {"", "RGGB", "BGGR", "GRBG", "GBRG"};
    std::string b = blocks[static_cast<int>(pattern)];
    if (dx % 2 != 0) b = {b[1], b[0], b[3], b[2]};
    if (dy % 2 != 0) b = {b[2], b[3], b[0], b[1]};
    for (int k = 1; k <= 4; ++k)
        if (b == blocks[k]) return static_cast<BayerPattern>(k);
    return pattern;
}

cv::Mat demosaic(const cv::Mat& raw, BayerPattern pattern) {
    if (pattern == BayerPattern::None) return raw;
    if (raw.channels() != 1 || (raw.depth() != CV_8U && raw.depth() != CV_16U))
        throw InputError("a Bayer frame must have one 8- or 16-bit channel, this one has " +
                         std::to_string(raw.channels()) + " channels");
    if (raw.cols < 2 || raw.rows < 2) throw InputError("a Bayer frame must be at least 2x2, not " + sizeText(raw));
    // OpenCV names a pattern by the second row's second and third pixels, so its "BG" is the
    // sensor's RGGB.
    int code = cv::COLOR_BayerBG2BGR;
    switch (pattern) {
        case BayerPattern::Rggb: code = cv::COLOR_BayerBG2BGR; break;
        case BayerPattern::Bggr: code = cv::COLOR_BayerRG2BGR; break;
        case BayerPattern::Grbg: code = cv::COLOR_BayerGB2BGR; break;
        case BayerPattern::Gbrg: code = cv::COLOR_BayerGR2BGR; break;
        case BayerPattern::None: break;
    }
    cv::Mat bgr;
    cv::cvtColor(raw, bgr, code);
    return bgr;
}

std::pair<cv::Mat, cv::Mat> deinterleaveBytes(const cv::Mat& raw) {
    if (raw.empty()) throw InputError("interleaved frame is empty");
    cv::Mat bytes;
    if (raw.type() == CV_16UC1) {
        // The same memory read as two bytes per pixel, whatever the host's byte order.
        bytes = cv::Mat(raw.rows, raw.cols, CV_8UC2, const_cast<uchar*>(raw.data), raw.step);
    } else if (raw.type() == CV_8UC2) {
        bytes = raw;
    } else {
        throw InputError("an interleaved 16-bit stereo frame needs two bytes per pixel; this " + sizeText(raw) +
                         " frame has " + std::to_string(raw.elemSize()) +
                         " (is the camera in its 16-bit stereo mode?)");
    }
    cv::Mat planes[2];
    cv::split(bytes, planes);
    return {planes[0], planes[1]};
}

std::pair<cv::Mat, cv::Mat> frameHalves(const cv::Mat& frame, FrameLayout layout) {
    switch (layout) {
        case FrameLayout::SideBySide: {
            if (frame.cols % 2 != 0)
                throw InputError("a side-by-side frame needs an even width, this one is " + sizeText(frame));
            const int half = frame.cols / 2;
            return {frame.colRange(0, half), frame.colRange(half, frame.cols)};
        }
        case FrameLayout::TopBottom: {
            if (frame.rows % 2 != 0)
                throw InputError("a top-and-bottom frame needs an even height, this one is " + sizeText(frame));
            const int half = frame.rows / 2;
            return {frame.rowRange(0, half), frame.rowRange(half, frame.rows)};
        }
        case FrameLayout::Interleaved16: break;
    }
    throw InputError("an interleaved 16-bit stereo frame has no halves: its views are its bytes");
}

std::pair<cv::Mat, cv::Mat> splitStereoFrame(const cv::Mat& raw, const FrameFormat& format) {
    if (raw.empty()) throw InputError("camera frame is empty");
    cv::Mat first, second;
    BayerPattern first_pattern = format.bayer, second_pattern = format.bayer;
    switch (format.layout) {
        case FrameLayout::SideBySide:
        case FrameLayout::TopBottom: {
            const auto [a, b] = frameHalves(raw, format.layout);
            first = a.clone();
            second = b.clone();
            // The second half's mosaic starts where the first ends.
            const bool side_by_side = format.layout == FrameLayout::SideBySide;
            second_pattern = shiftedPattern(format.bayer, side_by_side ? a.cols : 0, side_by_side ? 0 : a.rows);
            break;
        }
        case FrameLayout::Interleaved16: {
            // Byte 0 is the right camera's, byte 1 the left's: the layout's order is (left, right).
            auto [byte0, byte1] = deinterleaveBytes(raw);
            first = byte1;
            second = byte0;
            break;
        }
    }
    cv::Mat left = demosaic(first, first_pattern);
    cv::Mat right = demosaic(second, second_pattern);
    if (format.swap_views) std::swap(left, right);
    return {left, right};
}

}  // namespace landsite
