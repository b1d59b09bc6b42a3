#pragma once
// The images a stereo rig would see of one of synth's scenes: each pixel's rays are cast from the
// camera's eye at the scene's solids (synth's SceneCaster) and coloured by synth's surface texture
// with a fine grain (synth::SurfaceTexture's grain_m): block matching needs detail at the scale of a
// pixel, 4-6 mm at the heights the thesis flew, finer than synth's own scenes need.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/SceneCaster.h"
#include "landsite/synth/StereoCamera.h"
#include "landsite/synth/SurfaceTexture.h"

namespace landsite {

class SimRigRenderer {
public:
    // InputError for an object of an unknown shape.
    SimRigRenderer(std::vector<SceneObject> objects, std::uint64_t seed);

    // RGB (0..255) of the surface `hit` from `eye` along `direction`, lit from above.
    Eigen::Vector3d colour(const synth::SceneHit& hit, const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) const;

    // What `camera` sees from `eye` (camera axes, frame of synth's reference camera): 8-bit BGR,
    // `supersample`^2 rays per pixel. `object_ids`, when given, gets the object seen through each
    // pixel's centre (CV_32S, -1 for none).
    cv::Mat render(const StereoCamera& camera, const Eigen::Vector3d& eye, int supersample,
                   cv::Mat* object_ids = nullptr) const;

    const synth::SceneCaster& caster() const { return caster_; }
    const std::vector<SceneObject>& objects() const { return objects_; }

private:
    std::vector<SceneObject> objects_;
    synth::SceneCaster caster_;
    synth::SurfaceTexture texture_;
};

}  // namespace landsite
