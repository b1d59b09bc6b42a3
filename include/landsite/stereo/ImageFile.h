#pragma once
// Reading an image a user named, with a message that says what is wrong when it cannot be read.
#include <filesystem>

#include <opencv2/core.hpp>

namespace landsite {

// The file as 8-bit BGR or grey (16-bit PNGs keep their depth), decoded by io/ImageCodec.h (PNG,
// JPEG, BMP, binary PGM/PPM, TGA). Throws InputError for a missing file, a folder, or a file that
// does not decode.
cv::Mat readImageFile(const std::filesystem::path& path);

// A grey 8-bit file (converted to one channel when it is colour, to 8 bits when 16), e.g.
// Middlebury's occlusion mask.
cv::Mat readGreyImageFile(const std::filesystem::path& path);

}  // namespace landsite
