#pragma once
// The cells' verdicts laid on the ground: a raster in the ground frame (GroundFrame.h), layers in
// the manner of grid_map, each pixel taking the cell whose pixels its ground point projects into.
// Distances on it are metres on the ground, whatever the camera's height or tilt, so the vehicle's
// disc and the obstacle margin are one distance transform each.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/CellResult.h"
#include "landsite/analysis/GridBinning.h"
#include "landsite/analysis/GroundFrame.h"
#include "landsite/analysis/PinholeModel.h"

namespace landsite {

// The row-major index of the cell of a width x height raster (cell (0, 0)'s centre at `origin`,
// 1 / inv_resolution a side) that holds ground point g, or -1 when g is off it (or not finite).
// The ground map's and the elevation map's indexAt, and the elevation map's per-point passes,
// which hoist the reciprocal: inline, rounded by truncation once known non-negative.
inline std::ptrdiff_t rasterIndexAt(const Eigen::Vector2d& origin, double inv_resolution, int width, int height,
                                    const Eigen::Vector2d& g) {
    const double x = (g.x() - origin.x()) * inv_resolution + 0.5, y = (g.y() - origin.y()) * inv_resolution + 0.5;
    if (!(x >= 0 && y >= 0 && x < width && y < height)) return -1;
    return static_cast<std::ptrdiff_t>(static_cast<int>(y)) * width + static_cast<int>(x);
}

enum class GroundState : std::uint8_t {
    Outside = 0,  // not in the camera's view
    Unknown = 1,  // seen, but its cell has too few points or no plane
    Unsafe = 2,
    Safe = 3,
};

struct GroundMap {
    double resolution_m = 0;                         // pixel side
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // ground (u, v) of pixel (0, 0)'s centre
    int width = 0, height = 0;                       // pixels along u, along v
    int grid_cols = 0;                               // of the analysis grid `cell` indexes
    // Row-major, width * height, pixel (x, y) at index y * width + x.
    std::vector<GroundState> state;
    std::vector<std::uint8_t> obstruction;  // 1 where the cell is an obstruction
    std::vector<std::int32_t> cell;         // row-major grid index of the cell, -1 outside
    std::vector<float> slope_deg;           // the cell's, 0 without a plane
    std::vector<float> roughness_m;         // the cell's
    // Filled by computeClearances():
    std::vector<float> clearance_m;          // to the nearest pixel that is not Safe; the view's edge
                                             // counts (pixels outside the raster are Outside)
    std::vector<float> obstacle_distance_m;  // to the nearest obstruction pixel, infinity for none

    std::size_t size() const { return static_cast<std::size_t>(width) * height; }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    Eigen::Vector2d centre(int x, int y) const {
        return origin + resolution_m * Eigen::Vector2d(x, y);
    }
    // The pixel holding ground point g, or -1 when g is off the raster.
    std::ptrdiff_t indexAt(const Eigen::Vector2d& g) const;
    // Allocates every layer for width x height, state Outside, cell -1, zero elsewhere.
    void resize(int width, int height);
};

// The raster of the cells' verdicts. Its extent is the ground under the cells' centroids, plus a
// cell all round; its pixel a third of the median ground size of a cell, but never finer than
// `finest_m` (a tenth of the vehicle's radius is plenty to place its disc) nor a raster larger
// than 1024 x 1024. Each pixel takes the worst cell its ground square is seen in (any unsafe cell
// makes it Unsafe, else any unknown one Unknown), so a pixel coarser than a cell misses none.
// Empty (width 0) without a valid frame and camera. Fills the clearances too.
GroundMap rasterizeGround(std::span<const CellResult> cells, const GridBinning& binning, const GroundFrame& frame,
                          const PinholeModel& camera, double finest_m = 0);

// clearance_m and obstacle_distance_m from state and obstruction: exact Euclidean distance
// transforms, pixel centre to pixel centre, less half a pixel (the near side of the blocked pixel).
void computeClearances(GroundMap& map);

}  // namespace landsite
