#pragma once
// Anything that gives stereo frames: the simulated rig, a USB stereo camera (libuvc), a V4L2
// device, a folder replayed. Data flows one way: a source never calls the stereo or the analysis.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "landsite/core/Scene.h"
#include "landsite/stereo/StereoCalibration.h"

namespace landsite {

struct StereoFrame {
    cv::Mat left, right;        // raw views (8-bit BGR or grey, or 16-bit), one size
    std::int64_t timestamp = 0; // seconds since the epoch when the frame was taken
    std::string name;           // where it came from, for messages ("frame 3", "left07.jpg")
    // A finished cloud instead of images: a replayed data set. The stereo stage is skipped.
    std::shared_ptr<const Scene> scene;
    // A calibration file that came with this frame (beside a replayed pair); empty: the source's.
    std::string calibration_file;
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    // The next frame; nothing when the source has ended (a replay played out). Throws DeviceError
    // when a camera fails (unplugged, stopped streaming) and InputError for an unreadable file.
    virtual std::optional<StereoFrame> next() = 0;
    // One line for a person: what the source is and how it was set up.
    virtual std::string describe() const = 0;
    // The calibration, when the source knows it (the simulated rig, a folder with a calib file).
    virtual std::optional<StereoCalibration> calibration() const { return std::nullopt; }
    // What the user should know about how the source was set up and is not an error (a replayed
    // image that has no other view), one sentence each.
    virtual std::vector<std::string> warnings() const { return {}; }
};

}  // namespace landsite
