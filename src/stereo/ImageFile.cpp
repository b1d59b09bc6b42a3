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

// Grey with alpha keeps its grey; RGB and RGBA take the conversion codes given.
cv::Mat convertChannels(cv::Mat image, int from_rgb, int from_rgba) {
    if (image.channels() == 2) cv::extractChannel(image, image, 0);
    else if (image.channels() == 3) cv::cvtColor(image, image, from_rgb);
    else if (image.channels() == 4) cv::cvtColor(image, image, from_rgba);
    return image;
}

}  // namespace

cv::Mat readImageFile(const std::filesystem::path& path) {
    DecodedImage decoded = decodeImageFile(path);
    return convertChannels(toMat(decoded), cv::COLOR_RGB2BGR, cv::COLOR_RGBA2BGR);  // OpenCV's order
}

cv::Mat readGreyImageFile(const std::filesystem::path& path) {
    DecodedImage decoded = decodeImageFile(path);
    cv::Mat image = convertChannels(toMat(decoded), cv::COLOR_RGB2GRAY, cv::COLOR_RGBA2GRAY);
    if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 257.0);
    return image;
}

}  // namespace landsite
