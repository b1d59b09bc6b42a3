#pragma once
// A synthetic object standing on ground below a camera that looks straight down: its local x along
// the camera's x, its y against the camera's y, its z up toward the camera.
#include <string>

#include <Eigen/Core>

#include "landsite/synth/GroundTruth.h"

namespace landsite::test {

inline SceneObject standingObject(int id, SurfaceLabel label, const std::string& shape, const Eigen::Vector3d& centre,
                                  const Eigen::Vector3d& size) {
    SceneObject o;
    o.id = id;
    o.label = label;
    o.shape = shape;
    o.centre = centre;
    o.axes.col(0) = Eigen::Vector3d(1, 0, 0);
    o.axes.col(1) = Eigen::Vector3d(0, -1, 0);
    o.axes.col(2) = Eigen::Vector3d(0, 0, -1);
    o.size = size;
    return o;
}

// Level ground `height` metres below such a camera: its normal, local z, up toward the camera.
inline SceneObject groundBelow(double height) {
    SceneObject g;
    g.id = 0;
    g.label = SurfaceLabel::Ground;
    g.shape = "plane";
    g.centre = {0, 0, height};
    g.axes.col(0) = Eigen::Vector3d(0, 1, 0);
    g.axes.col(1) = Eigen::Vector3d(1, 0, 0);
    g.axes.col(2) = Eigen::Vector3d(0, 0, -1);
    return g;
}

}  // namespace landsite::test
