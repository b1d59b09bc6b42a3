#pragma once
// What the analysis says about one grid cell (GridAnalysis.h runs it).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GridBinning.h"

namespace landsite {

enum class Verdict { Safe, Unsafe, Unknown };
const char* toString(Verdict verdict);

// Why a cell is not safe. A cell may have several reasons; a safe cell has none.
enum CellReason : std::uint32_t {
    kTooFewPoints = 1u << 0,     // fewer than min_points: unknown
    kNoPlane = 1u << 1,          // the points are degenerate (a line): unknown
    kTooSteep = 1u << 2,         // slope over max_slope
    kSlopeUncertain = 1u << 3,   // slope + k sigma over max_slope
    kNeighborsDiffer = 1u << 4,  // mean neighbour angle over max_neighbor
    kTooRough = 1u << 5,         // roughness_m over max_residual
    kNoNeighbors = 1u << 6,      // no neighbouring plane to compare with: unknown
    kStep = 1u << 7,             // a neighbouring plane's height at the shared edge differs by > max_step
    kKurtosis = 1u << 8,         // residual kurtosis over max_kurtosis (only when that test is on)
    kMapHazard = 1u << 9,        // some of its points stand in an obstructed or uneven elevation-map column
};
// Reason names as the report spells them ("too_steep", ...), in bit order.
std::vector<std::string> reasonNames(std::uint32_t reasons);

// Everything the analysis says about one cell. Figures that need a plane are empty without one.
struct CellResult {
    int row = 0, col = 0;
    int points = 0;
    GridBinning::PixelBounds pixels{};
    Verdict verdict = Verdict::Unknown;
    std::uint32_t reasons = 0;

    bool has_plane = false;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, normal . up >= 0
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // metres, camera frame
    double slope_deg = 0;
    double slope_sigma_deg = 0;
    std::optional<double> neighbor_deg;  // mean angle to the neighbouring planes (up to 8)
    std::optional<double> kurtosis;      // excess kurtosis of the residuals (eq. 19)
    double rms_m = 0;                    // RMS point-to-plane distance
    double max_residual_m = 0;           // largest point-to-plane distance
    // largest distance after a 3x3-pixel mean (CellMetrics.h): what kTooRough judges
    double roughness_m = 0;
    double relief_m = 0;  // highest less lowest of those 3x3-pixel means: how far the surface rises
    // The largest height difference, along the vertical, between this cell's plane and a 4-way
    // neighbour's at the midpoint of their centroids (grid_map's step filter); 0 without planes.
    double step_m = 0;
    // How far this cell stands above its surroundings: the larger of relief_m and the largest
    // step up from a 4-way neighbour (this plane higher). Over max_obstacle_m it is an obstruction.
    double obstacle_height_m = 0;
    bool obstruction = false;
    Eigen::Vector2d size_m = Eigen::Vector2d::Zero();  // extent on the plane along image x, y
    // The cell's patch of plane, for drawing: corners in the order (x0,y0) (x1,y0) (x1,y1) (x0,y1)
    // of the image directions. Zero without a plane (Eigen leaves a vector's numbers unset).
    std::array<Eigen::Vector3d, 4> corners{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero()};
};

}  // namespace landsite
