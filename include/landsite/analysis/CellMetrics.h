#pragma once
#include <array>
#include <optional>
#include <cstdint>
#include <span>
#include <vector>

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
// `distances`, when given, receives each point's signed distance to the plane.
CellMetrics measureCell(std::span<const Eigen::Vector3d> points, const PlaneFit& plane,
                        std::vector<float>* distances = nullptr);

// Reused from cell to cell so that measuring roughness allocates nothing.
struct RoughnessScratch {
    std::vector<float> sum, count, row_sum, row_count;
};

// The roughness the verdict judges: the largest |mean point-to-plane distance| over the 3x3 pixel
// window around each point of the cell (windows holding at least 3 points). Stereo noise is
// independent from pixel to pixel, so the window divides its spread by about sqrt(6) (a third of
// the pixels have no point), while a step, an edge or an obstacle two or more pixels wide keeps
// most of its height. The raw largest distance of a 30x30 cell at 2.44 m is ~3 sigma of depth
// noise, about 0.045 m, too close to any useful limit to tell ground from a 5 cm obstacle.
// `pixels` are (row, col) of each point, relative to the cell's top-left pixel.
double windowedMaxResidual(std::span<const Eigen::Vector3d> points,
                           std::span<const std::array<int, 2>> pixels, int width, int height,
                           const PlaneFit& plane, RoughnessScratch& scratch);

// The same from each point's signed distance and its pixel's index in the cell's grid padded by
// one pixel all round (index = (row + 1) * (width + 2) + col + 1), as the analysis has them.
// `relief`, when given, receives the highest less the lowest of those window means: how far the
// surface under the cell rises, which a step across it splits between the two signs.
double windowedMaxResidual(std::span<const float> distances, std::span<const std::uint32_t> padded_pixels,
                           int width, int height, RoughnessScratch& scratch, double* relief = nullptr);

}  // namespace landsite
