#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace landsite {

// The scene presets of `landsite synth --scene`.
enum class SynthSceneKind {
    Pallet,     // flat ground with a wooden pallet tilted by tilt_deg near the image centre
    Obstacles,  // boxes, half barrels, a steep ramp, a step, debris and clear flat areas
    Holes,      // flat ground with regions that have no points
    Large,      // the obstacle field with exactly `points` points
    Overhang,   // a table and a footbridge over open ground, to be seen obliquely (camera_pitch_deg)
    Road,       // a road with kerbs, pavements and parked cars ahead, for a forward-looking camera
};
const char* toString(SynthSceneKind kind);
SynthSceneKind parseSynthSceneKind(const std::string& text);  // throws OptionsError

// A region of the image where stereo finds nothing (a shadow, water, a glare spot): a disc with its
// centre at (u * width, v * height) and radius `radius * width`, so that it scales with the image.
struct HoleRegion {
    double u = 0.5;
    double v = 0.5;
    double radius = 0.1;
};

// Everything that makes a synthetic scene. A seed and a spec reproduce a scene exactly, on any
// platform (the generator uses std::mt19937_64 and its own distributions).
struct SynthSpec {
    SynthSceneKind scene = SynthSceneKind::Pallet;
    std::uint64_t seed = 1;
    std::int64_t timestamp = 0;  // copied into Scene::timestamp

    // Camera. width = height = 0: 640 x 480, grown at 4:3 when `points` needs more pixels.
    // focal_px = 0: the Bumblebee2's 493 px scaled by width / 640 (the same field of view).
    int width = 0;
    int height = 0;
    double focal_px = 0;
    double baseline_m = 0.12;
    double camera_height_m = 2.44;  // above the ground, looking straight down
    double max_depth_m = 5.0;       // the thesis's depth limit: points at z >= this are dropped
    // The camera turned up from looking straight down by this much about its x axis, toward the
    // ground's -y: at 90 it looks ahead along the ground with the sky at the image's top. The
    // scene is laid out on level ground as at 0 (the overhang and the road around the place where
    // the optical axis meets the ground, or straight ahead) and the true vertical turns with it.
    double camera_pitch_deg = 0.0;

    // Stereo noise and dropout.
    double noise_px = 0.15;              // Gaussian sigma of the disparity
    double dropout = 0.25;               // chance that a pixel with texture has no point
    double low_texture_fraction = 0.10;  // share of the image in textureless blobs with no points
    std::int64_t points = 0;  // > 0: exactly this many points (random dropout replaced by a draw)

    // The pallet (scenes pallet): a board of length x width x thickness whose top is tilted by
    // tilt_deg about its width axis, the low edge resting on the ground and the end at +length
    // raised. Its centre is at ground position (pallet_x_m, pallet_y_m) in the camera's x, y, and
    // its length runs at pallet_yaw_deg from the image x axis toward image y.
    double tilt_deg = 15.89;
    double pallet_x_m = 0.0;
    double pallet_y_m = 0.0;
    double pallet_yaw_deg = 0.0;
    double pallet_length_m = 1.2;
    double pallet_width_m = 0.8;
    double pallet_thickness_m = 0.14;

    // The ground plane, tilted by ground_tilt_deg about a horizontal axis through the point below
    // the camera, the axis at ground_tilt_axis_deg from the image x axis. Objects stay placed on the
    // level ground z = camera_height_m, so on tilted ground they stand in it or above it.
    double ground_tilt_deg = 0.0;
    double ground_tilt_axis_deg = 90.0;

    // Regions with no points, in addition to those of the holes preset.
    std::vector<HoleRegion> holes;

    // Throws OptionsError naming the first value out of range.
    void check() const;
};

}  // namespace landsite
