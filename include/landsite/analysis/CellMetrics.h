#pragma once
#include <array>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "landsite/analysis/PlaneFit.h"

namespace landsite {

// What the points of a cell say about its fitted plane: the residual figures of chapter IV and the
// patch of plane they cover.
struct CellMetrics {
    double rms_m = 0;           // RMS point-to-plane distance
    double max_residual_m = 0;  // largest point-to-plane distance
    // Excess kurtosis of the signed distances about their mean (eq. 19, m4 / m2^2 - 3); empty when
    // the points lie on the plane to within float rounding (m2 ~ 0), where the ratio is noise.
    std::optional<double> kurtosis;
    // Extent of the points along the image-x and image-y directions as they lie in the plane.
    Eigen::Vector2d size_m = Eigen::Vector2d::Zero();
    // That rectangle on the plane: (x0,y0) (x1,y0) (x1,y1) (x0,y1).
    std::array<Eigen::Vector3d, 4> corners{};
};

// The in-plane axes used for size_m and corners: the camera's x axis projected into the plane, and
// the direction in the plane at right angles to it that points along the camera's y axis. (For a
// plane seen edge-on along x, the projected y axis comes first instead.)
struct PlaneAxes {
    Eigen::Vector3d x, y;
};
PlaneAxes planeAxes(const Eigen::Vector3d& normal);

// Two passes over the points (which should be the ones the plane was fitted to).
CellMetrics measureCell(std::span<const Eigen::Vector3d> points, const PlaneFit& plane);

}  // namespace landsite
