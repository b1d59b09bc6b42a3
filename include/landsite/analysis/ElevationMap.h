#pragma once
// The ground as a Gaussian elevation map (Tomita and Ho 2024; PX4's safe landing planner): a raster
// in the ground frame (GroundFrame.h, u and v along the ground, heights along its vertical) whose
// cells hold what the points above them say: how many, their mean height weighted by each point's
// own depth noise, that mean's sigma, and the lowest, highest and second highest point of the
// column. The landing decision is made on these means (FootprintMap.h), whose noise shrinks with
// the number of points, instead of on the extremes of raw samples, whose spread grows with it.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GroundFrame.h"
#include "landsite/analysis/PinholeModel.h"
#include "landsite/core/Scene.h"

namespace landsite {

// Stereo depth noise: sigma_z = z^2 sigma_d / (f B).
struct DepthNoise {
    double focal_baseline_pxm = 0;  // f B, pixel metres
    double disparity_sigma_px = 0.15;
    bool from_data = false;  // f B measured from the points (z * disparity), else given or assumed
    bool assumed = false;    // neither the data nor the options gave f B: the thesis's Bumblebee2
    // The points carry disparities, but their z d do not agree on one f B (a disparity stored
    // without the principal points' offset, or not a stereo cloud's).
    bool disparities_disagree = false;
    double sigmaAt(double depth_m) const { return depth_m * depth_m * disparity_sigma_px / focal_baseline_pxm; }
};

// The thesis's camera (Bumblebee2: f 493 px, B 0.12 m), assumed when nothing gives f B.
inline constexpr double kAssumedFocalBaselinePxm = 493.0 * 0.12;

// f B from the points' own disparities: the median of z * d over points with d > 0, when those
// agree (their middle half within 5 % of the median). Point.d counts 1/256 pixel in Triclops',
// synth's and landsite's stereo files, whole pixels in others: the unit taken is the one that
// gives, with the camera's focal length, a baseline B of 2 cm to 2 m (1/256 when both do, or
// without a camera). Else `given` when > 0, else the assumed camera's.
DepthNoise estimateDepthNoise(const Scene& scene, double disparity_sigma_px, double given_focal_baseline_pxm = 0,
                              const PinholeModel& camera = {});

struct ElevationMapOptions {
    double resolution_m = 0.05;  // the analysis uses a tenth of the vehicle's radius
    // The extent: the points' 1st to 99th percentiles along u and v, widened by a quarter of that
    // span each way and clipped to the points' own extremes, so a few wild points cannot stretch
    // the map; then at most max_side cells along each axis about the middle.
    int max_side = 1024;
    double max_height_m = 1e9;  // points higher than this (the camera: above it nothing is in the way) are left out
};

struct ElevationMap {
    double resolution_m = 0;
    // Ground (u, v) of cell (0, 0)'s centre; built maps put every centre on multiples of the resolution.
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    int width = 0, height = 0;                          // cells along u, along v
    DepthNoise noise;
    // Row-major, cell (x, y) at y * width + x. Heights in metres above the ground frame's plane.
    std::vector<std::uint32_t> count;  // points in the column
    std::vector<float> mean_m;         // weighted by 1 / sigma_z^2; NaN where unknown
    std::vector<float> mean_sigma_m;   // of that mean: 1 / sqrt(sum of weights), or the sample
                                       // spread / sqrt(n) where the surface varies more than noise
    std::vector<float> point_sigma_m;  // a point's depth noise there, sqrt(n / sum of weights)
    std::vector<float> spread_m;       // the weighted standard deviation of the column's heights
    std::vector<float> min_m, max_m;   // the column's lowest and highest point
    std::vector<float> second_m;       // its second highest (the highest when it holds one point)
    std::vector<std::uint8_t> filled;  // 1: no point, but the cells on both sides hold some
    // 1 where the whole cell, at its height, lies inside the image (every cell when no camera was
    // given): a cell the view's edge cuts holds points, but not of all of its ground.
    std::vector<std::uint8_t> in_view;
    // The camera and image the map was seen with (camera.valid false when none was given).
    PinholeModel camera;
    int image_width = 0, image_height = 0;
    // Per point of the scene the map was built from, the cell under it (-1: off the map, or not
    // a usable point), whether or not the point counts in the column (above max_height it does
    // not): what the cells' pass over the same points reads instead of projecting them again.
    std::vector<std::int32_t> point_cell;
    std::size_t points_used = 0;       // points that fell on the map
    std::size_t points_dropped = 0;    // points off it (beyond its extent, or above max_height)

    std::size_t size() const { return static_cast<std::size_t>(width) * height; }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    bool known(std::size_t k) const { return count[k] > 0 || filled[k]; }
    Eigen::Vector2d centre(int x, int y) const { return origin + resolution_m * Eigen::Vector2d(x, y); }
    // The cell holding ground point g, or -1 when off the map.
    std::ptrdiff_t indexAt(const Eigen::Vector2d& g) const;
};

// The elevation map of a scene's points in `frame`; empty (width 0) without a valid frame or points.
// A cell with no point is unknown, except one between two known cells along a row or column,
// which takes their mean (filled): no gap wider than one cell is ever filled.
// `camera`, when valid, tells which cells lie wholly in the view (in_view).
ElevationMap buildElevationMap(const Scene& scene, const GroundFrame& frame, const DepthNoise& noise,
                               const ElevationMapOptions& options, const PinholeModel& camera = {});
// The same into `map`, reusing its storage.
void buildElevationMap(const Scene& scene, const GroundFrame& frame, const DepthNoise& noise,
                       const ElevationMapOptions& options, ElevationMap& map, const PinholeModel& camera = {});

// The standard normal distribution: Phi(x), and its inverse for p in (0, 1).
double normalCdf(double x);
double normalQuantile(double p);

}  // namespace landsite
