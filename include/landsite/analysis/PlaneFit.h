#pragma once
#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/core/Point.h"

namespace landsite {

// A plane n . X = offset fitted to a set of points, with the uncertainty of its normal.
struct PlaneFit {
    Eigen::Vector3d normal;      // unit, oriented so that normal . up >= 0
    Eigen::Vector3d centroid;    // mean of the points (metres, camera frame)
    double offset = 0;           // normal . X for points on the plane
    Eigen::Matrix3d normal_cov;  // covariance of the unit normal (radians^2), from the fit
    int points = 0;
};

// Fits a plane to points[indices] by `method`. `up` orients the normal and is the regression
// axis of the Ols method. Returns nothing for fewer than 4 points or a degenerate set.
std::optional<PlaneFit> fitPlane(std::span<const Point> points,
                                 std::span<const std::uint32_t> indices, FitMethod method,
                                 const Eigen::Vector3d& up);

// The same for points already gathered (metres, camera frame); the analysis fits each cell from
// a contiguous copy of its points.
std::optional<PlaneFit> fitPlane(std::span<const Eigen::Vector3d> points, FitMethod method,
                                 const Eigen::Vector3d& up);

// Angle in degrees between the plane's normal and `up` (eq. 18 with the true normal).
double slopeDegrees(const Eigen::Vector3d& normal, const Eigen::Vector3d& up);

// Standard error in degrees of that angle, from the fit's normal covariance. Where the slope is
// within its own noise of zero (sin(slope) <= the RMS angular error of the normal) the direction of
// tilt is unknown and that RMS error, sqrt(trace(normal_cov)), is returned instead.
double slopeSigmaDegrees(const PlaneFit& fit, const Eigen::Vector3d& up);

// Angle in degrees between two unit normals.
double angleBetweenDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
// Angle in degrees between the planes of two unit normals: at most 90, whichever way each normal
// points (two walls of a fold, each normal turned toward the vertical, can be 120 degrees apart).
double planeAngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace landsite
