#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/synth/StereoCamera.h"
#include "landsite/synth/SurfaceLabel.h"
#include "landsite/synth/SynthSpec.h"

namespace landsite {

// One object of a synthetic scene, in the camera frame (metres). `axes` holds the object's own
// unit axes as columns: 0 along its length, 1 along its width, 2 out of its top; `size` its extent
// along them. Shapes:
//   "plane"          the ground: centre is the point below the camera, axes.col(2) its normal
//   "box"            an oriented box (boxes, the pallet, the step, debris)
//   "wedge"          a ramp: rises along axes.col(0) from the ground to size(2) at the far end
//   "half_cylinder"  a half barrel lying on the ground: axis axes.col(0), size (length, 2r, r)
struct SceneObject {
    int id = 0;  // index in GroundTruth::objects, the value of GroundTruth::object_ids
    SurfaceLabel label = SurfaceLabel::Ground;
    std::string shape;
    std::string name;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // centre of the footprint on the ground for
                                                       // wedges and half cylinders, else the middle
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Vector3d top_normal = Eigen::Vector3d::Zero();  // unit, pointing away from the ground
    double slope_deg = 0;                                 // of the top surface against the vertical
    double height_m = 0;  // highest point above the level ground
};

// A rectangle of the ground, in camera x, y (metres), that holds no object: where a lander should
// find landing sites.
struct ClearArea {
    std::string name;
    Eigen::Vector2d min = Eigen::Vector2d::Zero();
    Eigen::Vector2d max = Eigen::Vector2d::Zero();
    bool contains(double x, double y) const {
        return x >= min.x() && x <= max.x() && y >= min.y() && y <= max.y();
    }
};

// What a synthetic scene really is, pixel by pixel, before noise and dropout.
struct GroundTruth {
    SynthSpec spec;       // as made, with the image size and focal length filled in
    StereoCamera camera;  // the camera that spec gave
    std::size_t point_count = 0;
    Eigen::Vector3d up{0.0, 0.0, -1.0};                     // the true vertical, camera frame
    Eigen::Vector3d ground_normal{0.0, 0.0, -1.0};          // unit, pointing at the camera
    std::vector<SceneObject> objects;                       // objects[0] is the ground
    std::vector<ClearArea> clear_areas;
    std::vector<HoleRegion> holes;                          // the preset's and the spec's

    // Row-major, width * height. A pixel with no surface within the depth limit has label None,
    // object id -1, depth 0 and a zero normal. A hole pixel keeps its surface's depth, normal and
    // object id; only its label says Hole.
    std::vector<SurfaceLabel> labels;
    std::vector<std::int32_t> object_ids;
    std::vector<float> depth;             // true z, metres
    std::vector<Eigen::Vector3f> normals;  // true unit surface normal, facing the camera

    int width() const { return camera.width; }
    int height() const { return camera.height; }
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(i) * camera.width + j;
    }
    SurfaceLabel label(int i, int j) const { return labels[index(i, j)]; }
    // The label of the surface a pixel sees, holes looked through.
    SurfaceLabel surfaceLabel(int i, int j) const;
    // The true 3D point a pixel sees (camera frame); meaningful where object_ids >= 0.
    Eigen::Vector3d point(int i, int j) const;
    // Height of a camera-frame point above the level ground.
    double heightAboveGround(const Eigen::Vector3d& p) const {
        return spec.camera_height_m + up.dot(p);
    }
    const SceneObject* findObject(SurfaceLabel label) const;  // the first with this label
};

}  // namespace landsite
