#pragma once
// The images a stereo rig would see of one of synth's scenes: each pixel's rays are cast from the
// camera's eye at synth's solids for the scene's objects (ground plane, boxes, wedges, half
// barrels) and coloured by a texture that is a function of the surface point, so that the two
// views agree as a real scene's would. The texture is the rig's own, finer than synth's surface
// colours (4-6 mm grain, what block matching needs at the heights the thesis flew).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "landsite/synth/ConvexSolid.h"
#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/StereoCamera.h"

namespace landsite {

class SimRigRenderer {
public:
    SimRigRenderer(std::vector<SceneObject> objects, std::uint64_t seed);

    struct Hit {
        double t = 0;  // along the direction given
        int object = -1;  // index into objects()
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, out of the solid
    };
    // The nearest surface along origin + t * direction, t > 0.
    std::optional<Hit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
    // RGB (0..255) of a hit, lit from above.
    Eigen::Vector3d colour(const Hit& hit) const;

    // What `camera` sees from `eye` (camera axes, frame of synth's reference camera): 8-bit BGR,
    // `supersample`^2 rays per pixel. `object_ids`, when given, gets the object seen through each
    // pixel's centre (CV_32S, -1 for none).
    cv::Mat render(const StereoCamera& camera, const Eigen::Vector3d& eye, int supersample,
                   cv::Mat* object_ids = nullptr) const;

    const std::vector<SceneObject>& objects() const { return objects_; }

private:
    // What the caster keeps beside each object's solid: a bounding sphere to skip it quickly
    // (infinite radius for the ground) and the turn into the object's frame, where its texture lies.
    struct Placement {
        Eigen::Matrix3d to_local;
        Eigen::Vector3d sphere_centre;
        double sphere_radius = 0;
    };
    std::vector<SceneObject> objects_;
    std::vector<synth::ConvexSolid> solids_;
    std::vector<Placement> placements_;
    std::uint64_t seed_;
};

}  // namespace landsite
