#pragma once
// A USB stereo camera through libuvc (on libusb): a Bumblebee-style rig that sends both views in
// one video frame, side by side, top and bottom, or interleaved 16-bit.
#include <cstdint>
#include <memory>
#include <string>

#include "landsite/capture/FrameLayout.h"
#include "landsite/capture/FrameSource.h"

namespace landsite {

struct UvcOptions {
    std::uint16_t vendor = 0, product = 0;  // 0: the first USB video class device
    std::string serial;                     // empty: any
    int width = 0, height = 0;              // of the whole camera frame; 0: the camera's default
    int fps = 0;                            // 0: any rate the camera offers at that size
    FrameFormat format;
    int timeout_ms = 2000;  // no frame for this long: the camera is reported gone
    void check() const;     // throws OptionsError
};

class UvcFrameSource : public FrameSource {
public:
    // Finds, opens and starts the camera. Throws DeviceError naming what failed: no USB, no
    // camera, no permission (with the udev rule that fixes it), no format that fits the layout.
    explicit UvcFrameSource(const UvcOptions& options);
    ~UvcFrameSource() override;

    std::optional<StereoFrame> next() override;
    std::string describe() const override;

private:
    struct Device;
    std::unique_ptr<Device> device_;
    UvcOptions options_;
    std::string description_;
    int frames_ = 0;
};

}  // namespace landsite
