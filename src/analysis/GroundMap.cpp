#include "landsite/analysis/GroundMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "landsite/analysis/DistanceTransform.h"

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

namespace {

// The ground the cells' centroids cover, a cell all round, and the pixel side; nullopt when no
// cell has points or their ground size is not positive.
struct RasterExtent {
    Eigen::Vector2d lo, hi;
    double resolution = 0;
};
std::optional<RasterExtent> rasterExtentOf(std::span<const CellResult> cells, const GroundFrame& frame, int rows,
                                           int cols, double finest_m) {
    Eigen::Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    std::vector<double> sizes;
    for (const CellResult& c : cells) {
        if (c.points == 0 || !c.centroid.allFinite()) continue;  // a point that is not a number: no centroid
        const Eigen::Vector2d g = frame.toGround(c.centroid);
        lo = lo.cwiseMin(g);
        hi = hi.cwiseMax(g);
        if (c.has_plane) sizes.push_back(0.5 * (c.size_m.x() + c.size_m.y()));
    }
    if (!(lo.x() <= hi.x())) return std::nullopt;
    double cell_size = median(std::move(sizes));
    if (!(cell_size > 0)) cell_size = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / std::max(rows, cols);
    if (!(cell_size > 0)) return std::nullopt;
    lo -= Eigen::Vector2d::Constant(cell_size);
    hi += Eigen::Vector2d::Constant(cell_size);
    const double longest = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    return RasterExtent{lo, hi, std::max({cell_size / kPixelsPerCell, finest_m, longest / kMaxSide})};
}

// Patches of neighbouring cells lie an image pixel apart (each spans its points, pixel centre to
// pixel centre): grown by three quarters of a pixel's ground size they meet, and reach a quarter
// pixel past the last pixel of the view.
std::vector<Footprint> cellFootprints(std::span<const CellResult> cells, const GroundFrame& frame) {
    std::vector<Footprint> footprints(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const CellResult& c = cells[k];
        if (!c.has_plane) continue;
        const double px = 0.5 * (c.size_m.x() / std::max(1, c.pixels.x1 - c.pixels.x0) +
                                 c.size_m.y() / std::max(1, c.pixels.y1 - c.pixels.y0));
        footprints[k] = footprintOf(c, frame, 0.75 * px);
    }
    return footprints;
}

// The image position of every pixel corner of the raster, shared by the four pixels that meet
// there; whether the camera sees it, and whether the cell it is seen in has points that reach it.
struct CornerImages {
    int stride = 0;  // width + 1
    std::vector<Eigen::Vector2d> pixel;
    std::vector<std::uint8_t> seen, covered;
    std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * stride + x; }
};
CornerImages projectCorners(const GroundMap& map, std::span<const Footprint> footprints, const GridBinning& binning,
                            const GroundFrame& frame, const PinholeModel& camera) {
    CornerImages out;
    out.stride = map.width + 1;
    const std::size_t n = static_cast<std::size_t>(out.stride) * (map.height + 1);
    out.pixel.resize(n);
    out.seen.assign(n, 0);
    out.covered.assign(n, 0);
    for (int y = 0; y <= map.height; ++y)
        for (int x = 0; x <= map.width; ++x) {
            const Eigen::Vector2d g = map.centre(x, y) - Eigen::Vector2d::Constant(0.5 * map.resolution_m);
            const auto pixel = camera.project(frame.fromGround(g));
            if (!pixel) continue;
            const std::size_t k = out.at(x, y);
            // Points sit on their pixels' centres (integer i, j): the nearest pixel holds it.
            out.pixel[k] = (pixel->array() + 0.5).floor().matrix();
            out.seen[k] = 1;
            const double i = out.pixel[k].x(), j = out.pixel[k].y();
            if (i >= 0 && j >= 0 && i < binning.height() && j < binning.width())
                out.covered[k] = footprints[static_cast<std::size_t>(binning.cellRowOf(static_cast<int>(i))) *
                                                binning.cols() +
                                            binning.cellColOf(static_cast<int>(j))]
                                     .holds(g);
        }
    return out;
}

// Pixel (x, y) of the map from the cells its ground square is seen in: the box of its corners'
// image positions (and its centre's), clipped to the image. Left Outside when its centre is not
// in the view.
void judgePixel(GroundMap& map, int x, int y, std::span<const CellResult> cells, std::span<const Footprint> footprints,
                const CornerImages& corners, const GridBinning& binning, const GroundFrame& frame,
                const PinholeModel& camera) {
    const int image_width = binning.width(), image_height = binning.height(), cols = binning.cols();
    auto cellRow = [&](double i) { return binning.cellRowOf(static_cast<int>(i)); };
    auto cellCol = [&](double j) { return binning.cellColOf(static_cast<int>(j)); };
    const Eigen::Vector2d g = map.centre(x, y);
    const auto centre = camera.project(frame.fromGround(g));
    if (!centre) return;
    const double ci = std::floor(centre->x() + 0.5), cj = std::floor(centre->y() + 0.5);
    if (!(ci >= 0 && cj >= 0 && ci < image_height && cj < image_width)) return;
    const std::array<std::size_t, 4> k = {corners.at(x, y), corners.at(x + 1, y), corners.at(x, y + 1),
                                          corners.at(x + 1, y + 1)};
    double i0 = ci, i1 = ci, j0 = cj, j1 = cj;
    for (const std::size_t c : k) {
        if (!corners.seen[c]) continue;
        i0 = std::min(i0, corners.pixel[c].x());
        i1 = std::max(i1, corners.pixel[c].x());
        j0 = std::min(j0, corners.pixel[c].y());
        j1 = std::max(j1, corners.pixel[c].y());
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
    // Ground is only known safe where the centre cell's points reach: a surface above or below the
    // ground plane (a plateau at the image's edge), or a cell cut by the depth limit, ends sooner
    // on the ground than its pixels do. Every corner of the pixel, and its centre, must be covered
    // for it to be known.
    const bool all_covered = std::all_of(k.begin(), k.end(), [&](std::size_t c) { return corners.covered[c] != 0; });
    if (!unsafe && !unknown && !(all_covered && footprints[centre_cell].holds(g))) unknown = true;
    map.state[at] = unsafe ? GroundState::Unsafe : unknown ? GroundState::Unknown : GroundState::Safe;
    map.cell[at] = static_cast<std::int32_t>(centre_cell);
    map.obstruction[at] = obstruction ? 1 : 0;
    map.slope_deg[at] = slope;
    map.roughness_m[at] = roughness;
}

}  // namespace

GroundMap rasterizeGround(std::span<const CellResult> cells, const GridBinning& binning, const GroundFrame& frame,
                          const PinholeModel& camera, double finest_m) {
    GroundMap map;
    if (!frame.valid || !camera.valid || cells.empty() || binning.width() <= 0 || binning.height() <= 0) return map;
    const std::optional<RasterExtent> extent = rasterExtentOf(cells, frame, binning.rows(), binning.cols(), finest_m);
    if (!extent) return map;
    const double resolution = extent->resolution;
    map.resolution_m = resolution;
    map.grid_cols = binning.cols();
    map.origin = extent->lo + Eigen::Vector2d::Constant(0.5 * resolution);
    map.resize(std::clamp(static_cast<int>(std::ceil((extent->hi.x() - extent->lo.x()) / resolution)), 1, kMaxSide),
               std::clamp(static_cast<int>(std::ceil((extent->hi.y() - extent->lo.y()) / resolution)), 1, kMaxSide));
    // Each ground square takes the cells its corners and centre are seen in: what the camera sees
    // along the rays to it. Ground hidden behind an obstacle takes the obstacle's cells, which
    // keeps it from ever counting as clear.
    const std::vector<Footprint> footprints = cellFootprints(cells, frame);
    const CornerImages corners = projectCorners(map, footprints, binning, frame, camera);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) judgePixel(map, x, y, cells, footprints, corners, binning, frame, camera);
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
                                        : static_cast<float>(clearRadiusCells(to_unsafe[k]) * map.resolution_m);

    bool any = false;
    for (std::size_t k = 0; k < n; ++k) any |= (blocked[k] = map.obstruction[k]) != 0;
    if (!any) return;
    const std::vector<double> to_obstacle = squaredDistancesToBlocked(blocked, map.height, map.width, false);
    for (std::size_t k = 0; k < n; ++k)
        map.obstacle_distance_m[k] =
            blocked[k] ? 0.0f : static_cast<float>(clearRadiusCells(to_obstacle[k]) * map.resolution_m);
}

}  // namespace landsite
