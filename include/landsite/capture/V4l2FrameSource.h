#pragma once
// A stereo camera that the kernel's uvcvideo driver already serves as /dev/videoN, read through
// OpenCV's V4L2 backend (in a module loaded on first use, src/capture/V4l2Camera.h), with the same
// frame layouts as the libuvc driver.
#include <memory>
#include <string>

#include "landsite/capture/FrameLayout.h"
#include "landsite/capture/FrameSource.h"

namespace landsite {

class V4l2Camera;

struct V4l2Options {
    std::string device = "/dev/video0";
    int width = 0, height = 0;  // of the whole camera frame; 0: the driver's current size
    double fps = 0;             // 0: the driver's current rate
    FrameFormat format;
    void check() const;  // throws OptionsError
};

class V4l2FrameSource : public FrameSource {
public:
    // Throws DeviceError when the device is missing, cannot be opened (permissions: the video
    // group) or gives no first frame.
    explicit V4l2FrameSource(const V4l2Options& options);
    ~V4l2FrameSource() override;

    std::optional<StereoFrame> next() override;
    std::string describe() const override;

private:
    std::unique_ptr<V4l2Camera> camera_;
    V4l2Options options_;
    int frames_ = 0;
};

}  // namespace landsite
