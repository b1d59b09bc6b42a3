#pragma once
// A camera's payload bytes as an image, for the pixel codings UVC stereo cameras send. Pure: the
// USB driver hands over the bytes, this makes the cv::Mat that splitStereoFrame takes apart.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include <opencv2/core.hpp>

#include "landsite/capture/FrameLayout.h"

namespace landsite {

enum class PixelCoding {
    Yuyv,    // YUV 4:2:2, Y0 U Y1 V
    Uyvy,    // YUV 4:2:2, U Y0 V Y1
    Mjpeg,   // one JPEG per frame
    Grey8,   // 8-bit luminance
    Grey16,  // 16-bit luminance, little-endian (UVC "Y16")
    Bayer8,  // 8-bit raw mosaic (UVC "BY8")
    Rgb24,
    Bgr24,
};
const char* toString(PixelCoding coding);

// Bytes per pixel of an uncompressed coding; 0 for MJPEG.
int bytesPerPixel(PixelCoding coding);

// The frame as an image: BGR for colour codings, one channel for grey and Bayer, CV_16UC1 for
// Grey16; for the Interleaved16 layout the raw two bytes per pixel (CV_8UC2) whatever the coding
// claims, since such cameras label their stereo bytes YUYV or Y16. Throws InputError for a short
// or undecodable frame.
cv::Mat decodeRawFrame(const std::uint8_t* data, std::size_t bytes, int width, int height, PixelCoding coding,
                       FrameLayout layout);

// The left and right views of the frame: what splitStereoFrame gives of decodeRawFrame's image,
// pixel for pixel, and the same errors. Where the layout cuts the frame into halves and the
// coding is converted (YUYV, UYVY, RGB), each half is converted from the driver's bytes straight
// into its view, without the whole decoded frame in between (1.8 MB at 1280 x 480).
std::pair<cv::Mat, cv::Mat> decodeStereoFrame(const std::uint8_t* data, std::size_t bytes, int width, int height,
                                              PixelCoding coding, const FrameFormat& format);

}  // namespace landsite
