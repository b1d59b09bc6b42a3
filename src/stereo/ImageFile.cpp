#include "landsite/stereo/ImageFile.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

cv::Mat readWith(const std::filesystem::path& path, int flags) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not an image");
    cv::Mat image;
    try {
        image = cv::imread(path.string(), flags);
    } catch (const cv::Exception&) {
        image.release();
    }
    if (image.empty()) throw InputError(path.string() + ": not an image OpenCV can read (PNG, JPEG, PPM, TIFF, ...)");
    return image;
}

}  // namespace

cv::Mat readImageFile(const std::filesystem::path& path) {
    cv::Mat image = readWith(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
    if (image.depth() != CV_8U && image.depth() != CV_16U) image.convertTo(image, CV_8U);
    return image;
}

cv::Mat readGreyImageFile(const std::filesystem::path& path) { return readWith(path, cv::IMREAD_GRAYSCALE); }

}  // namespace landsite
