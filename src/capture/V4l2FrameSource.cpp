#include "landsite/capture/V4l2FrameSource.h"

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "V4l2Camera.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/core/Module.h"

namespace landsite {

std::unique_ptr<V4l2Camera> loadV4l2Camera() {
    std::string why;
    // The module stays loaded for the process: cameras made by it may outlive any one source.
    if (auto make = reinterpret_cast<MakeV4l2CameraFn>(findModuleEntry(kV4l2ModuleName, kV4l2CameraEntry, why)))
        return std::unique_ptr<V4l2Camera>(make());
    throw DeviceError("V4L2 capture needs " + why);
}

void V4l2Options::check() const {
    if (device.empty()) throw OptionsError("v4l2 needs a device such as /dev/video0");
    if (width < 0 || height < 0 || (width > 0) != (height > 0))
        throw OptionsError("camera frame size must be WIDTHxHEIGHT, both positive");
    if (fps < 0) throw OptionsError("frame rate must not be negative");
}

V4l2FrameSource::V4l2FrameSource(const V4l2Options& options) : options_(options) {
    options_.check();
    const std::string& path = options_.device;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw DeviceError(path + ": no such video device (`landsite devices` lists the cameras, `ls /dev/video*` the devices)");
    if (::access(path.c_str(), R_OK | W_OK) != 0)
        throw DeviceError(path + ": no permission; add yourself to the video group (sudo usermod -aG video $USER, then "
                                 "log in again)");
    camera_ = loadV4l2Camera();
    if (!camera_->open(path))
        throw DeviceError(path + ": cannot be opened as a V4L2 camera (busy, or not a capture device)");
    if (options_.width > 0) camera_->setFrameSize(options_.width, options_.height);
    if (options_.fps > 0) camera_->setFps(options_.fps);
    // Interleaved and Bayer frames must arrive as the camera's bytes, not converted to colour.
    if (options_.format.layout == FrameLayout::Interleaved16 || options_.format.bayer != BayerPattern::None)
        camera_->keepCameraBytes();
}

V4l2FrameSource::~V4l2FrameSource() = default;

std::optional<StereoFrame> V4l2FrameSource::next() {
    cv::Mat raw;
    std::string error;
    if (!camera_->read(raw, error)) {
        if (!error.empty()) throw DeviceError(options_.device + ": reading a frame failed (" + error + ")");
        throw DeviceError(options_.device + " stopped delivering frames (unplugged?)");
    }
    // Unconverted frames may come as one row of bytes: give them the frame's shape.
    const int w = camera_->frameWidth();
    const int h = camera_->frameHeight();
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
