#include "landsite/stereo/ImageFile.h"

#include <opencv2/imgproc.hpp>

#include "landsite/io/ImageCodec.h"

namespace landsite {
namespace {

// The decoded samples as a Mat of their depth and channels (RGB order, as decoded).
cv::Mat toMat(DecodedImage& d) {
    const int type = CV_MAKETYPE(d.bits == 16 ? CV_16U : CV_8U, d.channels);
    void* data = d.bits == 16 ? static_cast<void*>(d.words.data()) : static_cast<void*>(d.bytes.data());
    return cv::Mat(d.height, d.width, type, data).clone();
}

}  // namespace

cv::Mat readImageFile(const std::filesystem::path& path) {
    DecodedImage decoded = decodeImageFile(path);
    cv::Mat image = toMat(decoded);
    // OpenCV's order is BGR; grey with alpha keeps its grey.
    switch (image.channels()) {
        case 2: cv::extractChannel(image, image, 0); break;
        case 3: cv::cvtColor(image, image, cv::COLOR_RGB2BGR); break;
        case 4: cv::cvtColor(image, image, cv::COLOR_RGBA2BGR); break;
        default: break;
    }
    return image;
}

cv::Mat readGreyImageFile(const std::filesystem::path& path) {
    DecodedImage decoded = decodeImageFile(path);
    cv::Mat image = toMat(decoded);
    switch (image.channels()) {
        case 2: cv::extractChannel(image, image, 0); break;
        case 3: cv::cvtColor(image, image, cv::COLOR_RGB2GRAY); break;
        case 4: cv::cvtColor(image, image, cv::COLOR_RGBA2GRAY); break;
        default: break;
    }
    if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 257.0);
    return image;
}

}  // namespace landsite
