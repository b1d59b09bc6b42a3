#pragma once
// Synthetic scenes with ground truth, modelled on the thesis's Bumblebee looking straight down at a
// model landing site: every pixel is ray-cast against ground, pallet, boxes, half barrels, a ramp,
// a step and debris; the nearest hit gives the true depth, normal and label; the depth is turned
// into a disparity, Gaussian noise added there, and the point put back on its pixel's ray, so that
// the noise lies along the rays and the depth noise grows with depth squared, as in stereo.
// docs/synth.md describes the scenes and the noise model.
#include "landsite/core/Scene.h"
#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/SynthSpec.h"

namespace landsite {

// Point::d of a synthetic point is the noisy disparity in Triclops' 16-bit subpixel units: pixels
// times 256 (the high byte the whole pixels, the low byte the fraction), rounded.
inline constexpr double kDisparityUnitsPerPixel = 256.0;

struct SyntheticScene {
    Scene scene;
    GroundTruth truth;
};

// Builds the scene `spec` describes. Checks the spec first (OptionsError); throws OptionsError too
// when `points` asks for more points than an explicitly sized image can give.
SyntheticScene makeScene(const SynthSpec& spec);

}  // namespace landsite
