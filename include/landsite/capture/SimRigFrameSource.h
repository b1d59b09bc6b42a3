#pragma once
// A simulated stereo rig over the thesis's model landing site (Figure 22): grass, a wooden pallet
// at a chosen tilt, two half barrels and scattered debris, seen straight down from a chosen height.
// The scene is synth's (the pallet preset, with the obstacle preset's barrels and debris); the two
// views are rendered by SimRigRenderer, the right one the reference as on the Bumblebee.
#include <cstdint>
#include <memory>
#include <vector>

#include "landsite/capture/FrameSource.h"
#include "landsite/capture/SimRigRenderer.h"
#include "landsite/synth/StereoCamera.h"

namespace landsite {

struct SimRigOptions {
    // One frame per height, metres above the ground; the thesis's descent is 2.44, 2.11, 1.42.
    std::vector<double> heights{2.44};
    double tilt_deg = 15.89;  // the pallet's (Table 7: 0, 4.10, 13.07, 15.89, 21.29, 26.52)
    double baseline_m = 0.12;
    double focal_px = 0;      // 0: the Bumblebee2's 493 px at 640 wide, scaled with the width
    int width = 640, height = 480;
    bool clutter = true;      // the half barrels and the debris
    std::uint64_t seed = 1;
    double sensor_noise = 1.0;  // grey levels (sigma) added to each view, different every frame
    int supersample = 2;        // rays per pixel side
    bool repeat = false;        // cycle through the heights instead of ending after the last
    void check() const;         // throws OptionsError
};

// What the rig really saw for the last frame, for tests and for checking a run.
struct SimRigTruth {
    double height_m = 0;
    StereoCamera camera;             // the reference (right) camera; the left eye is at x = -baseline
    std::vector<SceneObject> objects;
    cv::Mat object_ids;              // CV_32S per right-image pixel: index into objects, -1 none
    Eigen::Vector3d up{0, 0, -1};    // the true vertical, camera frame
};

class SimRigFrameSource : public FrameSource {
public:
    explicit SimRigFrameSource(const SimRigOptions& options);
    ~SimRigFrameSource() override;

    std::optional<StereoFrame> next() override;
    std::string describe() const override;
    // An ideal rectified rig: P1 = [f 0 cx 0], P2 = [f 0 cx -f B]; no distortion.
    std::optional<StereoCalibration> calibration() const override;

    const SimRigTruth& truth() const { return truth_; }

private:
    struct Rendered;
    const Rendered& renderedAt(std::size_t height_index);

    SimRigOptions options_;
    StereoCamera camera_;
    std::vector<std::unique_ptr<Rendered>> rendered_;  // per height, made on first use
    static constexpr int kNoisePool = 7;  // odd, so the two views' draws pair differently each round
    std::vector<cv::Mat> noise_pool_;
    std::size_t position_ = 0;
    std::uint64_t frame_count_ = 0;
    SimRigTruth truth_;
};

}  // namespace landsite
