#pragma once
// Small synthetic scenes whose truth is easy to reason about, shared by the evaluation's tests.
#include "landsite/synth/SyntheticScene.h"

namespace landsite::test {

// Level grass and nothing else: synth's pallet preset with the pallet far outside the view.
inline SynthSpec flatGround(std::uint64_t seed = 1) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.seed = seed;
    spec.pallet_x_m = 30.0;
    return spec;
}

// Level grass with a level pallet (1.2 x 0.8 x 0.14 m, its length along image x) centred on the
// ground at (0, -0.6) in the camera's x, y: 0.14 m is above the 0.10 m obstacle limit.
inline SynthSpec levelPallet(std::uint64_t seed = 1) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.seed = seed;
    spec.tilt_deg = 0.0;
    spec.pallet_x_m = 0.0;
    spec.pallet_y_m = -0.6;
    return spec;
}

}  // namespace landsite::test
