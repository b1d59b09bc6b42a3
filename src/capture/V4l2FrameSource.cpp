#include "landsite/capture/V4l2FrameSource.h"

#include <ctime>
#include <filesystem>

#include <unistd.h>

#include <opencv2/videoio.hpp>

#include "landsite/capture/DeviceError.h"

namespace landsite {

void V4l2Options::check() const {
    if (device.empty()) throw OptionsError("v4l2 needs a device such as /dev/video0");
    if (width < 0 || height < 0 || (width > 0) != (height > 0))
        throw OptionsError("camera frame size must be WIDTHxHEIGHT, both positive");
    if (fps < 0) throw OptionsError("frame rate must not be negative");
}

V4l2FrameSource::V4l2FrameSource(const V4l2Options& options)
    : capture_(std::make_unique<cv::VideoCapture>()), options_(options) {
    options_.check();
    const std::string& path = options_.device;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw DeviceError(path + ": no such video device (`landsite devices` lists the cameras, `ls /dev/video*` the devices)");
    if (::access(path.c_str(), R_OK | W_OK) != 0)
        throw DeviceError(path + ": no permission; add yourself to the video group (sudo usermod -aG video $USER, then "
                                 "log in again)");
    bool opened = false;
    try {
        opened = capture_->open(path, cv::CAP_V4L2);
    } catch (const cv::Exception&) {
        opened = false;
    }
    if (!opened) throw DeviceError(path + ": cannot be opened as a V4L2 camera (busy, or not a capture device)");
    if (options_.width > 0) {
        capture_->set(cv::CAP_PROP_FRAME_WIDTH, options_.width);
        capture_->set(cv::CAP_PROP_FRAME_HEIGHT, options_.height);
    }
    if (options_.fps > 0) capture_->set(cv::CAP_PROP_FPS, options_.fps);
    // Interleaved and Bayer frames must arrive as the camera's bytes, not converted to colour.
    if (options_.format.layout == FrameLayout::Interleaved16 || options_.format.bayer != BayerPattern::None)
        capture_->set(cv::CAP_PROP_CONVERT_RGB, 0);
}

V4l2FrameSource::~V4l2FrameSource() = default;

std::optional<StereoFrame> V4l2FrameSource::next() {
    cv::Mat raw;
    bool ok = false;
    try {
        ok = capture_->read(raw);
    } catch (const cv::Exception& e) {
        throw DeviceError(options_.device + ": reading a frame failed (" + e.err + ")");
    }
    if (!ok || raw.empty())
        throw DeviceError(options_.device + " stopped delivering frames (unplugged?)");
    // Unconverted frames may come as one row of bytes: give them the frame's shape.
    const int w = static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_WIDTH));
    const int h = static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_HEIGHT));
    if (raw.rows == 1 && w > 0 && h > 0 && raw.total() * raw.elemSize() == static_cast<std::size_t>(w) * h * 2)
        raw = raw.reshape(2, h);
    else if (raw.rows == 1 && w > 0 && h > 0 && raw.total() * raw.elemSize() == static_cast<std::size_t>(w) * h)
        raw = raw.reshape(1, h);
    StereoFrame frame;
    std::tie(frame.left, frame.right) = splitStereoFrame(raw, options_.format);
    frame.timestamp = static_cast<std::int64_t>(std::time(nullptr));
    frame.name = "frame " + std::to_string(++frames_);
    return frame;
}

std::string V4l2FrameSource::describe() const {
    return "v4l2 " + options_.device + ", " + toString(options_.format.layout) + " layout" +
           (options_.format.bayer != BayerPattern::None ? std::string(", Bayer ") + toString(options_.format.bayer) : "");
}

}  // namespace landsite
