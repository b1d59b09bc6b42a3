#pragma once
// How a stereo camera packs its two views into one video frame, and the pure functions that take
// them apart: side by side, top and bottom, or the Bumblebee's interleaved 16-bit stereo image
// (each pixel two bytes, one per camera), with Bayer demosaicing for raw sensors.
#include <string>
#include <utility>

#include <opencv2/core.hpp>

namespace landsite {

enum class FrameLayout {
    SideBySide,     // left view in the left half, right view in the right half (ZED, ELP, ...)
    TopBottom,      // left view on top
    Interleaved16,  // two bytes per pixel, byte 0 the right camera, byte 1 the left (Bumblebee2
                    // in Point Grey's little-endian mode, what dc1394_deinterlace_stereo expects)
};
const char* toString(FrameLayout layout);
FrameLayout parseFrameLayout(const std::string& text);  // "sbs" | "tb" | "interleaved16"

// The colour filter of a raw sensor, named by its top-left 2x2 block read row by row.
enum class BayerPattern { None, Rggb, Bggr, Grbg, Gbrg };
const char* toString(BayerPattern pattern);
BayerPattern parseBayerPattern(const std::string& text);  // "none" | "rggb" | "bggr" | "grbg" | "gbrg"

struct FrameFormat {
    FrameLayout layout = FrameLayout::SideBySide;
    BayerPattern bayer = BayerPattern::None;  // demosaic each view when not None
    bool swap_views = false;                  // the views are the other way round from the layout's order
};

// The pattern seen from a crop starting dx columns and dy rows into the mosaic.
BayerPattern shiftedPattern(BayerPattern pattern, int dx, int dy);

// A raw mosaic (CV_8UC1 or CV_16UC1) demosaiced to BGR of the same depth (cv::cvtColor
// COLOR_Bayer*); `pattern` None returns the image unchanged.
cv::Mat demosaic(const cv::Mat& raw, BayerPattern pattern);

// The two byte planes of a 16-bit interleaved image: byte 0 and byte 1 of each pixel as stored in
// memory, CV_8UC1 each. Takes CV_16UC1 or CV_8UC2. Throws InputError for other types.
std::pair<cv::Mat, cv::Mat> deinterleaveBytes(const cv::Mat& raw);

// The two halves of a side-by-side or top-and-bottom frame, in the layout's order, as views into
// `frame` (no pixel is copied). Throws InputError for an odd width side by side or an odd height
// top and bottom, and for the interleaved layout, which has no halves.
std::pair<cv::Mat, cv::Mat> frameHalves(const cv::Mat& frame, FrameLayout layout);

// The left and right views of one camera frame. Throws InputError when the frame does not fit the
// layout (an odd width side by side, one byte per pixel interleaved, ...).
std::pair<cv::Mat, cv::Mat> splitStereoFrame(const cv::Mat& raw, const FrameFormat& format);

}  // namespace landsite
