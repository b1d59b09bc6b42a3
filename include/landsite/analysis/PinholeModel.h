#pragma once
// How the camera maps points to pixels, recovered from the scene itself: every point of a data set
// knows its pixel, and stereo points lie on their pixels' rays (j = fx x/z + cx, i = fy y/z + cy).
// The analysis needs it to put the grid's cells on the ground, including cells with no points.
#include <optional>

#include <Eigen/Core>

#include "landsite/core/Scene.h"

namespace landsite {

struct PinholeModel {
    bool valid = false;
    double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
    double rms_px = 0;                      // how far the points sit from the model's rays

    // Pixel (row i, column j) of a camera-frame point; nothing behind the camera (z <= 0).
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p) const;
};

// Least squares over (a sample of) the scene's points with z > 0. Invalid when fewer than 16 points
// or when the points do not span at least two distinct columns and rows.
PinholeModel estimatePinhole(const Scene& scene);

}  // namespace landsite
