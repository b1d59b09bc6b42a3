#pragma once
// Colours of the synthetic surfaces: grass-like noise on the ground, grained planks on the pallet,
// cardboard, grey metal, concrete. Stereo needs texture, so every material varies at the scale of
// a few pixels; the colour is a function of the 3D point, so the left and right views would agree.
#include <cstdint>

#include <Eigen/Core>

#include "SynthRandom.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite::synth {

class SurfaceTexture {
public:
    explicit SurfaceTexture(std::uint64_t seed) : noise_(seed) {}

    // RGB in 0..255 of `object` at camera-frame point p with unit normal n, lit from above.
    Eigen::Vector3d colour(const SceneObject& object, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& n) const;
    // The material's plain colour, for textureless patches (glare) and shadows.
    Eigen::Vector3d plainColour(const SceneObject& object, const Eigen::Vector3d& n) const;

private:
    Eigen::Vector3d material(const SceneObject& object, const Eigen::Vector3d& local) const;
    double shading(const Eigen::Vector3d& n) const;
    ValueNoise noise_;
};

}  // namespace landsite::synth
