#pragma once
// Colours of the synthetic surfaces: grass-like noise on the ground, grained planks on the pallet,
// cardboard, grey metal, concrete. Stereo needs texture, so every material varies at the scale of
// a few pixels; the colour is a function of the 3D point, so the left and right views agree. Public,
// so that the capture layer's sim rig colours synth's scenes as synth does.
#include <cstdint>

#include <Eigen/Core>

#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/ValueNoise.h"

namespace landsite::synth {

class SurfaceTexture {
public:
    // `grain_m` > 0 adds a fine grain of about that size to every material: what block matching
    // needs where images are matched (the sim rig's stereo pairs, about a pixel at the heights the
    // thesis flew); synth's own scenes, whose points come from the truth, have none.
    explicit SurfaceTexture(std::uint64_t seed, double grain_m = 0.0) : noise_(seed), grain_m_(grain_m) {}

    // RGB in 0..255 of `object` at camera-frame point p with unit normal n, lit from above.
    Eigen::Vector3d colour(const SceneObject& object, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& n) const;
    // The material's plain colour, for textureless patches (glare) and shadows.
    Eigen::Vector3d plainColour(const SceneObject& object, const Eigen::Vector3d& n) const;

private:
    Eigen::Vector3d material(const SceneObject& object, const Eigen::Vector3d& local) const;
    double grain(const SceneObject& object, const Eigen::Vector3d& local) const;
    double shading(const Eigen::Vector3d& n) const;
    ValueNoise noise_;
    double grain_m_;
};

}  // namespace landsite::synth
