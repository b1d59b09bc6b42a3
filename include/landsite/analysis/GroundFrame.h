#pragma once
// The ground under the camera: a plane found robustly among the cells' planes, the camera's height
// over it and tilt against it, and the in-plane axes that give places on the ground coordinates in
// metres. The thesis assumed the camera looks straight down; a camera looking 57 degrees off a
// table must still see the table as level.
#include <optional>
#include <span>

#include <Eigen/Core>

#include "landsite/analysis/CellResult.h"

namespace landsite {

struct GroundFrame {
    bool valid = false;
    Eigen::Vector3d up{0.0, 0.0, -1.0};  // unit, from the ground toward the camera (camera frame)
    double offset = 0;                   // the ground is up . X = offset; offset < 0, the camera above
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the point below the camera
    // In the ground: axis_u along the camera's x projected, axis_v = axis_u x up (the camera's y
    // projected, for a level camera). (u, v) are metres from the origin.
    Eigen::Vector3d axis_u{1.0, 0.0, 0.0};
    Eigen::Vector3d axis_v{0.0, 1.0, 0.0};
    double camera_height_m = 0;  // the camera centre's distance above the plane
    double camera_tilt_deg = 0;  // the angle between the optical axis and straight down
    int inlier_cells = 0;        // cells whose plane agrees with the ground
    int fitted_cells = 0;        // cells with a plane that were tried

    Eigen::Vector2d toGround(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d d = p - origin;
        return {axis_u.dot(d), axis_v.dot(d)};
    }
    // The camera-frame point at ground coordinates g, `height` metres above the plane.
    Eigen::Vector3d fromGround(const Eigen::Vector2d& g, double height = 0) const {
        return origin + g.x() * axis_u + g.y() * axis_v + height * up;
    }
    double heightOf(const Eigen::Vector3d& p) const { return up.dot(p) - offset; }
};

struct GroundFitOptions {
    // A cell agrees with a candidate plane when its centroid is within this of the plane and its
    // normal within max_angle_deg of the plane's normal.
    double max_distance_m = 0.03;
    double max_angle_deg = 10.0;
    int iterations = 200;   // RANSAC draws of three cells (deterministic: a fixed seed)
    int min_inliers = 3;
};

// RANSAC over the centroids of the cells with planes, each weighted by its points, then a total
// least squares refit over the inliers. With `up` given the plane's normal is that vertical and
// only its offset is estimated (the weighted median over the cells that agree); the tilt is still
// reported against it. Invalid (valid = false, up oriented toward the camera) with fewer than
// min_inliers agreeing cells.
GroundFrame estimateGroundFrame(std::span<const CellResult> cells, const std::optional<Eigen::Vector3d>& up,
                                const GroundFitOptions& options = {});

// `up` made to point from the points at the camera: the sign that puts the cells' centroids below.
Eigen::Vector3d upTowardCamera(std::span<const CellResult> cells, const Eigen::Vector3d& up);

}  // namespace landsite
