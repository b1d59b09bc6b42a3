#include "landsite/synth/SynthSpec.h"

#include <cmath>
#include <string>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

void require(bool ok, const std::string& message) {
    if (!ok) throw OptionsError(message);
}
bool finite(double v) { return std::isfinite(v); }

}  // namespace

const char* toString(SynthSceneKind kind) {
    switch (kind) {
        case SynthSceneKind::Pallet: return "pallet";
        case SynthSceneKind::Obstacles: return "obstacles";
        case SynthSceneKind::Holes: return "holes";
        case SynthSceneKind::Large: return "large";
        case SynthSceneKind::Overhang: return "overhang";
        case SynthSceneKind::Road: return "road";
    }
    return "unknown";
}

SynthSceneKind parseSynthSceneKind(const std::string& text) {
    for (SynthSceneKind k : {SynthSceneKind::Pallet, SynthSceneKind::Obstacles, SynthSceneKind::Holes,
                             SynthSceneKind::Large, SynthSceneKind::Overhang, SynthSceneKind::Road})
        if (text == toString(k)) return k;
    throw OptionsError("unknown scene '" + text + "' (expected pallet, obstacles, holes, large, overhang or road)");
}

void SynthSpec::check() const {
    require((width == 0) == (height == 0), "--size: give both the width and the height of the image, or neither");
    require(width >= 0 && height >= 0 && width <= 20000 && height <= 20000 &&
                static_cast<double>(width) * height <= 1.0e8,
            "--size: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be at least 1x1 and at most 1e8 pixels");
    require(focal_px == 0.0 || (finite(focal_px) && focal_px > 0.0), "--focal: the focal length must be positive (or 0 for the default)");
    require(finite(baseline_m) && baseline_m > 0.0 && baseline_m <= 10.0, "--baseline must be in (0, 10] m");
    require(finite(camera_height_m) && camera_height_m > 0.05 && camera_height_m <= 100.0,
            "--height: the camera height must be in (0.05, 100] m, not " + std::to_string(camera_height_m));
    require(finite(max_depth_m) && max_depth_m > 0.0, "--max-depth: the depth limit must be positive");
    require(finite(noise_px) && noise_px >= 0.0 && noise_px <= 10.0, "--noise: the disparity noise must be in [0, 10] px");
    require(finite(dropout) && dropout >= 0.0 && dropout < 1.0, "dropout must be in [0, 1)");
    require(finite(low_texture_fraction) && low_texture_fraction >= 0.0 && low_texture_fraction < 1.0,
            "low-texture fraction must be in [0, 1)");
    require(points >= 0 && points <= 100'000'000, "--points: the point count must be in [0, 1e8]");
    require(scene != SynthSceneKind::Large || points > 0, "--points: the large scene needs a point count above 0");
    require(finite(tilt_deg) && tilt_deg >= 0.0 && tilt_deg < 90.0, "--tilt: the pallet tilt must be in [0, 90) degrees");
    require(finite(pallet_x_m) && finite(pallet_y_m) && finite(pallet_yaw_deg), "pallet position must be finite");
    require(finite(pallet_length_m) && finite(pallet_width_m) && finite(pallet_thickness_m) && pallet_length_m > 0 &&
                pallet_width_m > 0 && pallet_thickness_m > 0,
            "pallet size must be positive");
    require(finite(ground_tilt_deg) && ground_tilt_deg >= 0.0 && ground_tilt_deg < 80.0,
            "--ground-tilt must be in [0, 80) degrees");
    require(finite(ground_tilt_axis_deg), "ground tilt axis must be finite");
    require(finite(camera_pitch_deg) && camera_pitch_deg >= 0.0 && camera_pitch_deg <= 90.0,
            "--camera-pitch must be in [0, 90] degrees (0: straight down, 90: straight ahead)");
    for (const HoleRegion& h : holes)
        require(finite(h.u) && finite(h.v) && finite(h.radius) && h.radius > 0.0,
                "--hole: a hole needs a finite centre and a positive radius");
}

}  // namespace landsite
