#include "landsite/analysis/GroundMap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "landsite/analysis/LandingSites.h"

namespace landsite {
namespace {

constexpr int kMaxSide = 1024;
// Pixels per cell side: fine enough that a disc's edge falls within a third of a cell.
constexpr double kPixelsPerCell = 3.0;

GroundState stateOf(const CellResult& cell) {
    switch (cell.verdict) {
        case Verdict::Safe: return GroundState::Safe;
        case Verdict::Unsafe: return GroundState::Unsafe;
        case Verdict::Unknown: return GroundState::Unknown;
    }
    return GroundState::Unknown;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

}  // namespace

std::ptrdiff_t GroundMap::indexAt(const Eigen::Vector2d& g) const {
    if (width <= 0 || !(resolution_m > 0)) return -1;
    const Eigen::Vector2d p = (g - origin) / resolution_m;
    const double x = std::floor(p.x() + 0.5), y = std::floor(p.y() + 0.5);
    if (!(x >= 0 && y >= 0 && x < width && y < height)) return -1;
    return static_cast<std::ptrdiff_t>(index(static_cast<int>(x), static_cast<int>(y)));
}

void GroundMap::resize(int w, int h) {
    width = w;
    height = h;
    const std::size_t n = size();
    state.assign(n, GroundState::Outside);
    obstruction.assign(n, 0);
    cell.assign(n, -1);
    slope_deg.assign(n, 0.0f);
    roughness_m.assign(n, 0.0f);
    clearance_m.assign(n, 0.0f);
    obstacle_distance_m.assign(n, std::numeric_limits<float>::infinity());
}

GroundMap rasterizeGround(std::span<const CellResult> cells, const GridBinning& binning, int image_width,
                          int image_height, const GroundFrame& frame, const PinholeModel& camera) {
    GroundMap map;
    if (!frame.valid || !camera.valid || cells.empty() || image_width <= 0 || image_height <= 0) return map;
    const int rows = binning.rows(), cols = binning.cols();

    Eigen::Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    std::vector<double> sizes;
    for (const CellResult& c : cells) {
        if (c.points == 0) continue;
        const Eigen::Vector2d g = frame.toGround(c.centroid);
        lo = lo.cwiseMin(g);
        hi = hi.cwiseMax(g);
        if (c.has_plane) sizes.push_back(0.5 * (c.size_m.x() + c.size_m.y()));
    }
    if (!(lo.x() <= hi.x())) return map;
    double cell_size = median(std::move(sizes));
    if (!(cell_size > 0)) cell_size = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / std::max(rows, cols);
    if (!(cell_size > 0)) return map;
    lo -= Eigen::Vector2d::Constant(cell_size);
    hi += Eigen::Vector2d::Constant(cell_size);
    double resolution = cell_size / kPixelsPerCell;
    const double longest = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    resolution = std::max(resolution, longest / kMaxSide);

    map.resolution_m = resolution;
    map.grid_cols = cols;
    map.origin = lo + Eigen::Vector2d::Constant(0.5 * resolution);
    map.resize(std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution)), 1, kMaxSide),
               std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution)), 1, kMaxSide));

    // Each ground point takes the cell that its pixel falls in: what the camera sees along the ray
    // to it. Ground hidden behind an obstacle takes the obstacle's cell, which keeps it from ever
    // counting as clear.
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const auto pixel = camera.project(frame.fromGround(map.centre(x, y)));
            if (!pixel) continue;
            const double i = std::floor(pixel->x()), j = std::floor(pixel->y());
            if (!(i >= 0 && j >= 0 && i < image_height && j < image_width)) continue;
            // The binning's own integer arithmetic: c = j * C / W, r = i * R / H.
            const int r = static_cast<int>(static_cast<long long>(i) * rows / image_height);
            const int c = static_cast<int>(static_cast<long long>(j) * cols / image_width);
            const std::size_t k = static_cast<std::size_t>(r) * cols + c;
            const CellResult& cell = cells[k];
            const std::size_t at = map.index(x, y);
            map.state[at] = stateOf(cell);
            map.cell[at] = static_cast<std::int32_t>(k);
            map.obstruction[at] = cell.obstruction ? 1 : 0;
            map.slope_deg[at] = static_cast<float>(cell.slope_deg);
            map.roughness_m[at] = static_cast<float>(cell.roughness_m);
        }
    computeClearances(map);
    return map;
}

void computeClearances(GroundMap& map) {
    const std::size_t n = map.size();
    map.clearance_m.assign(n, 0.0f);
    map.obstacle_distance_m.assign(n, std::numeric_limits<float>::infinity());
    if (n == 0) return;
    std::vector<std::uint8_t> blocked(n);
    for (std::size_t k = 0; k < n; ++k) blocked[k] = map.state[k] != GroundState::Safe;
    const std::vector<double> to_unsafe = squaredDistancesToBlocked(blocked, map.height, map.width, true);
    for (std::size_t k = 0; k < n; ++k)
        map.clearance_m[k] = blocked[k] ? 0.0f
                                        : static_cast<float>((std::sqrt(to_unsafe[k]) - 0.5) * map.resolution_m);

    bool any = false;
    for (std::size_t k = 0; k < n; ++k) any |= (blocked[k] = map.obstruction[k]) != 0;
    if (!any) return;
    const std::vector<double> to_obstacle = squaredDistancesToBlocked(blocked, map.height, map.width, false);
    for (std::size_t k = 0; k < n; ++k)
        map.obstacle_distance_m[k] =
            blocked[k] ? 0.0f : static_cast<float>(std::max(0.0, std::sqrt(to_obstacle[k]) - 0.5) * map.resolution_m);
}

}  // namespace landsite
