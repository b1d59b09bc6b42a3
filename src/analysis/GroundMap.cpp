#include "landsite/analysis/GroundMap.h"

#include <algorithm>
#include <array>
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

// Where a cell's points lie on the ground: its patch of plane (the points' extent on it) seen
// straight down, a convex quadrilateral, grown by `tolerance` so that neighbouring patches, a
// pixel apart in the image, still meet.
struct Footprint {
    std::array<Eigen::Vector2d, 4> corner{};
    double tolerance = 0;
    bool valid = false;
    bool holds(const Eigen::Vector2d& g) const {
        if (!valid) return false;
        // Inside a convex polygon wound counter-clockwise: left of (or within tolerance of) every edge.
        for (int k = 0; k < 4; ++k) {
            const Eigen::Vector2d a = corner[static_cast<std::size_t>(k)], b = corner[static_cast<std::size_t>((k + 1) % 4)];
            const Eigen::Vector2d edge = b - a;
            const double length = edge.norm();
            if (length < 1e-12) continue;
            const double side = (edge.x() * (g - a).y() - edge.y() * (g - a).x()) / length;
            if (side < -tolerance) return false;
        }
        return true;
    }
};

Footprint footprintOf(const CellResult& cell, const GroundFrame& frame, double tolerance) {
    Footprint f;
    for (std::size_t k = 0; k < 4; ++k) f.corner[k] = frame.toGround(cell.corners[k]);
    // Wind it counter-clockwise, whatever way the camera's axes lie on the ground.
    double area = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const Eigen::Vector2d& a = f.corner[k];
        const Eigen::Vector2d& b = f.corner[(k + 1) % 4];
        area += a.x() * b.y() - a.y() * b.x();
    }
    if (area < 0) std::reverse(f.corner.begin(), f.corner.end());
    f.tolerance = tolerance;
    f.valid = true;
    return f;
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
    return rasterIndexAt(origin, 1.0 / resolution_m, width, height, g);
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

GroundMap rasterizeGround(std::span<const CellResult> cells, const GridBinning& binning, const GroundFrame& frame,
                          const PinholeModel& camera, double finest_m) {
    const int image_width = binning.width(), image_height = binning.height();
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
    resolution = std::max({resolution, finest_m, longest / kMaxSide});

    map.resolution_m = resolution;
    map.grid_cols = cols;
    map.origin = lo + Eigen::Vector2d::Constant(0.5 * resolution);
    map.resize(std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution)), 1, kMaxSide),
               std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution)), 1, kMaxSide));

    // Each ground square takes the cells its corners and centre are seen in: what the camera sees
    // along the rays to it. Ground hidden behind an obstacle takes the obstacle's cells, which
    // keeps it from ever counting as clear.
    auto cellRow = [&](double i) { return binning.cellRowOf(static_cast<int>(i)); };
    auto cellCol = [&](double j) { return binning.cellColOf(static_cast<int>(j)); };
    // Patches of neighbouring cells lie an image pixel apart (each spans its points, pixel centre
    // to pixel centre): grown by three quarters of a pixel's ground size they meet, and reach a
    // quarter pixel past the last pixel of the view.
    std::vector<Footprint> footprints(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const CellResult& c = cells[k];
        if (!c.has_plane) continue;
        const double px = 0.5 * (c.size_m.x() / std::max(1, c.pixels.x1 - c.pixels.x0) +
                                 c.size_m.y() / std::max(1, c.pixels.y1 - c.pixels.y0));
        footprints[k] = footprintOf(c, frame, 0.75 * px);
    }

    // The image position of every pixel corner, shared by the four pixels that meet there.
    const int cw = map.width + 1;
    std::vector<Eigen::Vector2d> corners(static_cast<std::size_t>(cw) * (map.height + 1));
    std::vector<std::uint8_t> seen(corners.size(), 0), covered(corners.size(), 0);
    for (int y = 0; y <= map.height; ++y)
        for (int x = 0; x <= map.width; ++x) {
            const Eigen::Vector2d g = map.centre(x, y) - Eigen::Vector2d::Constant(0.5 * resolution);
            if (const auto pixel = camera.project(frame.fromGround(g))) {
                const std::size_t k = static_cast<std::size_t>(y) * cw + x;
                // Points sit on their pixels' centres (integer i, j): the nearest pixel holds it.
                corners[k] = (pixel->array() + 0.5).floor().matrix();
                seen[k] = 1;
                // A corner is covered when the cell it is seen in has points that reach it.
                const double i = corners[k].x(), j = corners[k].y();
                if (i >= 0 && j >= 0 && i < image_height && j < image_width)
                    covered[k] = footprints[static_cast<std::size_t>(cellRow(i)) * cols + cellCol(j)].holds(g);
            }
        }
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const Eigen::Vector2d g = map.centre(x, y);
            const auto centre = camera.project(frame.fromGround(g));
            if (!centre) continue;
            const double ci = std::floor(centre->x() + 0.5), cj = std::floor(centre->y() + 0.5);
            if (!(ci >= 0 && cj >= 0 && ci < image_height && cj < image_width)) continue;
            // The image box of the square's corners, clipped to the image.
            double i0 = ci, i1 = ci, j0 = cj, j1 = cj;
            for (const std::size_t k : {static_cast<std::size_t>(y) * cw + x, static_cast<std::size_t>(y) * cw + x + 1,
                                        static_cast<std::size_t>(y + 1) * cw + x, static_cast<std::size_t>(y + 1) * cw + x + 1}) {
                if (!seen[k]) continue;
                i0 = std::min(i0, corners[k].x());
                i1 = std::max(i1, corners[k].x());
                j0 = std::min(j0, corners[k].y());
                j1 = std::max(j1, corners[k].y());
            }
            const int r0 = cellRow(std::max(0.0, i0)), r1 = cellRow(std::min<double>(image_height - 1, i1));
            const int c0 = cellCol(std::max(0.0, j0)), c1 = cellCol(std::min<double>(image_width - 1, j1));
            bool unsafe = false, unknown = false, obstruction = false;
            float slope = 0, roughness = 0;
            for (int r = r0; r <= r1; ++r)
                for (int c = c0; c <= c1; ++c) {
                    const CellResult& cell = cells[static_cast<std::size_t>(r) * cols + c];
                    const GroundState state = stateOf(cell);
                    unsafe |= state == GroundState::Unsafe;
                    unknown |= state == GroundState::Unknown;
                    obstruction |= cell.obstruction;
                    slope = std::max(slope, static_cast<float>(cell.slope_deg));
                    roughness = std::max(roughness, static_cast<float>(cell.roughness_m));
                }
            const std::size_t at = map.index(x, y);
            const std::size_t centre_cell = static_cast<std::size_t>(cellRow(ci)) * cols + cellCol(cj);
            // Ground is only known safe where the centre cell's points reach: a surface above or
            // below the ground plane (a plateau at the image's edge), or a cell cut by the depth
            // limit, ends sooner on the ground than its pixels do.
            // Every corner of the pixel, and its centre, must be covered for it to be known.
            const std::size_t k00 = static_cast<std::size_t>(y) * cw + x;
            const bool all_covered = covered[k00] && covered[k00 + 1] && covered[k00 + cw] && covered[k00 + cw + 1];
            if (!unsafe && !unknown && !(all_covered && footprints[centre_cell].holds(g))) unknown = true;
            map.state[at] = unsafe ? GroundState::Unsafe : unknown ? GroundState::Unknown : GroundState::Safe;
            map.cell[at] = static_cast<std::int32_t>(centre_cell);
            map.obstruction[at] = obstruction ? 1 : 0;
            map.slope_deg[at] = slope;
            map.roughness_m[at] = roughness;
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
