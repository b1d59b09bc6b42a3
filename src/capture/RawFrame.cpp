#include "landsite/capture/RawFrame.h"

#include <cstring>
#include <optional>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"
#include "landsite/io/ImageCodec.h"

namespace landsite {

const char* toString(PixelCoding coding) {
    switch (coding) {
        case PixelCoding::Yuyv: return "YUYV";
        case PixelCoding::Uyvy: return "UYVY";
        case PixelCoding::Mjpeg: return "MJPEG";
        case PixelCoding::Grey8: return "GREY";
        case PixelCoding::Grey16: return "Y16";
        case PixelCoding::Bayer8: return "BY8";
        case PixelCoding::Rgb24: return "RGB3";
        case PixelCoding::Bgr24: return "BGR3";
    }
    return "?";
}

int bytesPerPixel(PixelCoding coding) {
    switch (coding) {
        case PixelCoding::Yuyv:
        case PixelCoding::Uyvy:
        case PixelCoding::Grey16: return 2;
        case PixelCoding::Grey8:
        case PixelCoding::Bayer8: return 1;
        case PixelCoding::Rgb24:
        case PixelCoding::Bgr24: return 3;
        case PixelCoding::Mjpeg: return 0;
    }
    return 0;
}

namespace {

// The codings decoded by a colour conversion of the bytes as they lie: OpenCV's code and the
// type the bytes are read as.
struct Conversion {
    int code;
    int type;
};
std::optional<Conversion> conversionOf(PixelCoding coding) {
    switch (coding) {
        case PixelCoding::Yuyv: return Conversion{cv::COLOR_YUV2BGR_YUYV, CV_8UC2};
        case PixelCoding::Uyvy: return Conversion{cv::COLOR_YUV2BGR_UYVY, CV_8UC2};
        case PixelCoding::Rgb24: return Conversion{cv::COLOR_RGB2BGR, CV_8UC3};
        default: return std::nullopt;
    }
}

}  // namespace

cv::Mat decodeRawFrame(const std::uint8_t* data, std::size_t bytes, int width, int height, PixelCoding coding,
                       FrameLayout layout) {
    if (width <= 0 || height <= 0) throw InputError("camera frame has no size");
    if (data == nullptr || bytes == 0) throw InputError("camera frame is empty");
    const std::string what = std::string(toString(coding)) + " frame " + std::to_string(width) + "x" + std::to_string(height);
    if (coding == PixelCoding::Mjpeg) {
        if (layout == FrameLayout::Interleaved16)
            throw InputError("an interleaved 16-bit stereo frame cannot come as MJPEG (lossy): choose an uncompressed format");
        DecodedImage decoded;
        try {
            decoded = decodeImage(data, bytes, what);
        } catch (const InputError&) {
            throw InputError(what + ": the JPEG does not decode (a torn frame?)");
        }
        if (decoded.bits != 8 || (decoded.channels != 3 && decoded.channels != 1))
            throw InputError(what + ": the JPEG is neither colour nor grey");
        if (decoded.width != width || decoded.height != height)
            throw InputError(what + ": the JPEG is " + std::to_string(decoded.width) + "x" + std::to_string(decoded.height));
        const cv::Mat rgb(height, width, CV_MAKETYPE(CV_8U, decoded.channels), decoded.bytes.data());
        cv::Mat image;
        cv::cvtColor(rgb, image, decoded.channels == 3 ? cv::COLOR_RGB2BGR : cv::COLOR_GRAY2BGR);
        return image;
    }
    const std::size_t needed = static_cast<std::size_t>(width) * height * bytesPerPixel(coding);
    if (bytes < needed)
        throw InputError(what + " is short: " + std::to_string(bytes) + " of " + std::to_string(needed) + " bytes");

    // The driver reuses its buffer for the next frame, so what is returned never points into it: a
    // frame kept as it came is copied, one converted is read once, straight into its own pixels.
    auto view = [&](int type) { return cv::Mat(height, width, type, const_cast<std::uint8_t*>(data)); };
    auto copy = [&](int type) { return view(type).clone(); };
    if (layout == FrameLayout::Interleaved16) {
        if (bytesPerPixel(coding) != 2)
            throw InputError(what + ": an interleaved 16-bit stereo frame needs a 2-byte coding (YUYV, UYVY or Y16)");
        return copy(CV_8UC2);
    }
    if (const std::optional<Conversion> conversion = conversionOf(coding)) {
        cv::Mat out;
        cv::cvtColor(view(conversion->type), out, conversion->code);
        return out;
    }
    switch (coding) {
        case PixelCoding::Grey8:
        case PixelCoding::Bayer8: return copy(CV_8UC1);
        case PixelCoding::Grey16: {
            cv::Mat wide(height, width, CV_16UC1);
            for (int r = 0; r < height; ++r) {
                const std::uint8_t* in = data + static_cast<std::size_t>(r) * width * 2;
                auto* o = wide.ptr<std::uint16_t>(r);
                for (int c = 0; c < width; ++c) o[c] = static_cast<std::uint16_t>(in[2 * c] | (in[2 * c + 1] << 8));
            }
            return wide;
        }
        case PixelCoding::Bgr24: return copy(CV_8UC3);
        default: break;
    }
    throw InputError(what + ": unsupported coding");
}

std::pair<cv::Mat, cv::Mat> decodeStereoFrame(const std::uint8_t* data, std::size_t bytes, int width, int height,
                                              PixelCoding coding, const FrameFormat& format) {
    const std::optional<Conversion> conversion = conversionOf(coding);
    const bool halves = format.layout == FrameLayout::SideBySide || format.layout == FrameLayout::TopBottom;
    // A YUV 4:2:2 pair of pixels shares its colour: the frame, and a half, must start on a pair.
    const bool whole_pairs = !conversion || conversion->type != CV_8UC2 ||
                             (width % 2 == 0 && (format.layout != FrameLayout::SideBySide || (width / 2) % 2 == 0));
    // Anything else, and a frame decodeRawFrame refuses, goes the general way (and its errors).
    const bool whole = width > 0 && height > 0 && data != nullptr &&
                       bytes >= static_cast<std::size_t>(width) * height * bytesPerPixel(coding);
    if (!conversion || !halves || format.bayer != BayerPattern::None || !whole_pairs || !whole)
        return splitStereoFrame(decodeRawFrame(data, bytes, width, height, coding, format.layout), format);

    const auto [first, second] =
        frameHalves(cv::Mat(height, width, conversion->type, const_cast<std::uint8_t*>(data)), format.layout);
    cv::Mat left, right;
    cv::cvtColor(first, left, conversion->code);
    cv::cvtColor(second, right, conversion->code);
    if (format.swap_views) std::swap(left, right);
    return {left, right};
}

}  // namespace landsite
