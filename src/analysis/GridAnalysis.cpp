#include "landsite/analysis/GridAnalysis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>

#include "landsite/analysis/CellMetrics.h"
#include "landsite/analysis/CellVerdict.h"
#include "landsite/analysis/LandingSites.h"
#include "landsite/analysis/PlaneFit.h"

namespace landsite {
namespace {

using Eigen::Vector3d;

// Below this many points per thread, starting a thread costs more than it saves.
constexpr std::size_t kPointsPerThread = 20000;

// The elevation map's cell is a tenth of the vehicle's radius: the footprint spans 20 cells, as
// planetary hazard detection spans a lander with a few to ten or more, whatever the height.
constexpr double kMapCellsPerRadius = 10.0;

struct CellScratch {
    std::vector<Vector3d> points;
    std::vector<std::uint32_t> pixels;  // index in the cell's padded pixel grid (CellMetrics.h)
    std::vector<float> distances;
    RoughnessScratch roughness;
};

// The figures of one cell that depend only on its own points. `scratch` holds the gathered points
// and is kept by the worker from cell to cell, so no cell allocates.
void measureOwnCell(const Scene& scene, const GridBinning& binning, int r, int c, const AnalysisOptions& options,
                    CellScratch& scratch, CellResult& out) {
    const std::span<const std::uint32_t> members = binning.cell(r, c);
    out.row = r;
    out.col = c;
    out.points = static_cast<int>(members.size());
    out.pixels = binning.pixelBounds(r, c);
    if (members.empty()) return;

    scratch.points.resize(members.size());
    scratch.pixels.resize(members.size());
    const Point* points = scene.points.data();
    const int width = out.pixels.x1 - out.pixels.x0, height = out.pixels.y1 - out.pixels.y0;
    const int stride = width + 2;
    // Offsets the pixel to the padded grid's coordinates: (i - y0 + 1) * stride + (j - x0 + 1).
    const int origin = (1 - out.pixels.y0) * stride + 1 - out.pixels.x0;
    for (std::size_t k = 0; k < members.size(); ++k) {
        const Point& p = points[members[k]];
        scratch.points[k] = Vector3d(p.x, p.y, p.z);
        scratch.pixels[k] = static_cast<std::uint32_t>(p.i * stride + p.j + origin);
    }
    const std::span<const Vector3d> cell_points(scratch.points);
    const std::optional<PlaneFit> fit = fitPlane(cell_points, options.fit, options.up);
    if (!fit) {
        Vector3d sum = Vector3d::Zero();
        for (const Vector3d& p : cell_points) sum += p;
        out.centroid = sum / static_cast<double>(members.size());
        return;
    }
    out.has_plane = true;
    out.normal = fit->normal;
    out.centroid = fit->centroid;
    out.slope_deg = slopeDegrees(fit->normal, options.up);
    out.slope_sigma_deg = slopeSigmaDegrees(*fit, options.up);
    const CellMetrics metrics = measureCell(cell_points, *fit, &scratch.distances);
    out.kurtosis = metrics.kurtosis;
    out.rms_m = metrics.rms_m;
    out.max_residual_m = metrics.max_residual_m;
    out.roughness_m = windowedMaxResidual(scratch.distances, scratch.pixels, width, height, scratch.roughness,
                                          &out.relief_m);
    out.size_m = metrics.size_m;
    out.corners = metrics.corners;
}

int threadsFor(const AnalysisOptions& options, std::size_t points) {
    int wanted = options.threads;
    if (wanted == 0) wanted = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t worth = std::max<std::size_t>(1, points / kPointsPerThread);
    return static_cast<int>(std::min<std::size_t>({static_cast<std::size_t>(wanted),
                                                   static_cast<std::size_t>(options.rows), worth}));
}

// The figures of every cell that depend only on its own points, on `threads` threads.
void measureCells(const Scene& scene, const GridBinning& binning, const AnalysisOptions& options, int threads,
                  std::vector<CellResult>& cells) {
    cells.assign(static_cast<std::size_t>(options.rows) * options.cols, CellResult{});
    std::size_t largest = 0;
    for (int r = 0; r < options.rows; ++r)
        for (int c = 0; c < options.cols; ++c) largest = std::max(largest, binning.cellSize(r, c));

    std::atomic<int> next_row{0};
    auto work = [&]() {
        CellScratch scratch;
        scratch.points.reserve(largest);
        scratch.pixels.reserve(largest);
        for (int r = next_row++; r < options.rows; r = next_row++)
            for (int c = 0; c < options.cols; ++c)
                measureOwnCell(scene, binning, r, c, options, scratch,
                               cells[static_cast<std::size_t>(r) * options.cols + c]);
    };
    std::vector<std::jthread> helpers;
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
}

}  // namespace

int GridAnalysis::count(Verdict v) const {
    return static_cast<int>(std::count_if(cells.begin(), cells.end(), [v](const CellResult& c) { return c.verdict == v; }));
}

void measureSteps(std::vector<CellResult>& cells, const AnalysisOptions& options, const Eigen::Vector3d& up) {
    const int rows = options.rows, cols = options.cols;
    auto at = [&](int r, int c) -> CellResult& { return cells[static_cast<std::size_t>(r) * cols + c]; };
    // Planes steeper than this have no meaningful height at a point (a wall's is anywhere on it).
    constexpr double kMinUpComponent = 0.2;
    std::vector<double> step_up(cells.size(), 0.0);
    for (CellResult& cell : cells) {
        cell.step_m = 0;
        cell.obstacle_height_m = 0;
        cell.obstruction = false;
    }
    // Only planes that describe their cells are compared: one fitted across a ramp's foot or a
    // box's edge is a compromise whose height at the edge means nothing (the cell itself is rough
    // or steep, and judged so).
    auto describes = [&](const CellResult& c) {
        return c.has_plane && c.roughness_m <= options.max_residual_m && c.slope_deg <= options.max_slope_deg;
    };
    auto compare = [&](int r, int c, int nr, int nc) {
        CellResult& a = at(r, c);
        CellResult& b = at(nr, nc);
        if (!describes(a) || !describes(b)) return;
        const double ua = a.normal.dot(up), ub = b.normal.dot(up);
        if (std::abs(ua) < kMinUpComponent || std::abs(ub) < kMinUpComponent) return;
        const Vector3d middle = 0.5 * (a.centroid + b.centroid);
        // Each plane's height above `middle` along the vertical through it.
        const double ha = a.normal.dot(a.centroid - middle) / ua;
        const double hb = b.normal.dot(b.centroid - middle) / ub;
        const double step = std::abs(ha - hb);
        a.step_m = std::max(a.step_m, step);
        b.step_m = std::max(b.step_m, step);
        const std::size_t ka = static_cast<std::size_t>(r) * cols + c, kb = static_cast<std::size_t>(nr) * cols + nc;
        if (ha > hb)
            step_up[ka] = std::max(step_up[ka], ha - hb);
        else
            step_up[kb] = std::max(step_up[kb], hb - ha);
    };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            if (c + 1 < cols) compare(r, c, r, c + 1);
            if (r + 1 < rows) compare(r, c, r + 1, c);
        }
    for (std::size_t k = 0; k < cells.size(); ++k) {
        CellResult& cell = cells[k];
        if (!cell.has_plane) continue;
        // A cell across an edge has its plane through the middle of the rise, half each side: its
        // relief, not its largest residual, is the edge's height.
        double height = std::max(cell.relief_m, step_up[k]);
        // A steep patch (a wall, a box's side) stands as high as it rises.
        if (cell.slope_deg > options.max_slope_deg) {
            double lo = up.dot(cell.corners[0]), hi = lo;
            for (const Vector3d& corner : cell.corners) {
                lo = std::min(lo, up.dot(corner));
                hi = std::max(hi, up.dot(corner));
            }
            height = std::max(height, hi - lo);
        }
        cell.obstacle_height_m = height;
        cell.obstruction = height > options.max_obstacle_m;
    }
}

void markMapHazards(const Scene& scene, const GridBinning& binning, const GroundFrame& frame, const ElevationMap& map,
                    const FootprintMap& footprints, double max_obstacle_m, std::vector<CellResult>& cells) {
    if (map.size() == 0 || footprints.size() != map.size()) return;
    // The hazard's map cells and their neighbours: an edge may run along a map cell's side, and
    // a point a centimetre from it then lies in the next cell, which the cell's plane averages over.
    static thread_local std::vector<std::uint8_t> near_hazard;
    near_hazard.assign(map.size(), 0);
    const int w = map.width, h = map.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // A rise that noise could make is not an obstruction of the map, but a cell has no
            // noise model: one over a rise within kMarginSigmas of the limit is unsafe, as a site's
            // margin is (checkSite).
            const std::size_t at = map.index(x, y);
            if (!(footprints.reasons[at] & (kMapObstruction | kMapUneven)) &&
                !(footprints.rise_m[at] + kMarginSigmas * footprints.deviation_sigma_m[at] > max_obstacle_m))
                continue;
            for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
                for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) near_hazard[map.index(xx, yy)] = 1;
        }
    const Eigen::Vector2d origin = map.origin;
    const double inv_res = 1.0 / map.resolution_m;
    const bool indexed = map.point_cell.size() == scene.points.size();  // built from these points
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const int cell = binning.cellIndexOf(k);
        if (cell < 0 || cells[static_cast<std::size_t>(cell)].verdict != Verdict::Safe) continue;
        const Point& p = scene.points[k];
        const std::ptrdiff_t at =
            indexed ? map.point_cell[k]
                    : rasterIndexAt(origin, inv_res, map.width, map.height, frame.toGround(Vector3d(p.x, p.y, p.z)));
        if (at < 0) continue;
        if (near_hazard[static_cast<std::size_t>(at)]) {
            CellResult& c = cells[static_cast<std::size_t>(cell)];
            c.verdict = Verdict::Unsafe;
            c.reasons |= kMapHazard;
        }
    }
}

void locateSites(std::span<LandingSite> sites, const PinholeModel& camera, const GridBinning& binning) {
    for (LandingSite& s : sites) {
        s.row = s.col = -1;
        if (!camera.valid) continue;
        const auto pixel = camera.project(s.centroid);
        if (!pixel) continue;
        const double i = std::floor(pixel->x() + 0.5), j = std::floor(pixel->y() + 0.5);
        if (!(i >= 0 && j >= 0 && i < binning.height() && j < binning.width())) continue;
        s.row = binning.cellRowOf(static_cast<int>(i));
        s.col = binning.cellColOf(static_cast<int>(j));
    }
}

namespace {

std::string percentText(double share) { return std::to_string(static_cast<int>(std::lround(100 * share))) + " %"; }

// The operator's warnings about the vertical and the noise model (docs/analysis.md).
void warnAboutVertical(const GridAnalysis& a, std::vector<std::string>& warnings) {
    warnings.clear();
    const AnalysisOptions& o = a.options;
    char text[320];
    if (o.up_auto && a.ground.valid && a.ground.camera_tilt_deg > o.max_tilt_deg) {
        std::snprintf(text, sizeof text,
                      "the ground found leans %.0f deg from the optical axis (over --max-tilt %.0f): it may be a wall "
                      "or a slope, not level ground; give the vertical with --up if it is known",
                      a.ground.camera_tilt_deg, o.max_tilt_deg);
        warnings.emplace_back(text);
    }
    if (a.ground.valid && a.elevation.points_used > 0 && a.ground_support < 0.3) {
        warnings.push_back("only " + percentText(a.ground_support) +
                           " of the points lie on ground reached from the plane found: it may not be the ground");
    }
    if (!o.up_auto && o.up == Eigen::Vector3d(0, 0, 1)) {
        int planes = 0, level = 0;
        for (const CellResult& c : a.cells)
            if (c.has_plane) {
                ++planes;
                level += c.slope_deg <= o.max_slope_deg;
            }
        if (planes > 0 && level < 0.1 * planes)
            warnings.push_back("almost no cell (" + percentText(double(level) / planes) +
                               ") is level against the default vertical (the optical axis): the camera may be "
                               "tilted; try --up auto or give a measured vertical with --up");
    }
    if (a.elevation.size() > 0 && a.elevation.noise.assumed) {
        std::snprintf(text, sizeof text,
                      "%s: depth noise assumed for the thesis's camera (f B %.1f px m); give --focal-baseline",
                      a.elevation.noise.disparities_disagree
                          ? "the points' disparities do not agree on one f B (z times d varies by over 5 %)"
                          : "the points carry no disparities",
                      a.elevation.noise.focal_baseline_pxm);
        warnings.emplace_back(text);
    }
}

double groundSupport(const ElevationMap& map, const FootprintMap& footprints, std::size_t points) {
    if (points == 0 || footprints.size() != map.size()) return 0;
    std::size_t on_ground = 0;
    for (std::size_t k = 0; k < map.size(); ++k)
        if (map.count[k] > 0 && !(footprints.reasons[k] & kMapOffGround)) on_ground += map.count[k];
    return static_cast<double>(on_ground) / static_cast<double>(points);
}

}  // namespace

void analyzeScene(const Scene& scene, AnalysisOptions options, GridAnalysis& analysis) {
    options.check();
    analysis.options = options;
    const int threads = threadsFor(options, scene.points.size());
    analysis.binning.assign(scene, options.rows, options.cols, threads);
    const GridBinning& binning = analysis.binning;
    measureCells(scene, binning, options, threads, analysis.cells);

    // The scene's own ground, and with --up auto a second pass judged against its vertical: the
    // Ols fit regresses along the vertical and every slope is measured from it.
    analysis.estimated_ground = estimateGroundFrame(analysis.cells, std::nullopt);
    if (options.up_auto && analysis.estimated_ground.valid) {
        options.up = analysis.estimated_ground.up;
        analysis.options.up = options.up;
        measureCells(scene, binning, options, threads, analysis.cells);
        analysis.ground = analysis.estimated_ground;
    } else {
        analysis.ground = estimateGroundFrame(analysis.cells, options.up);
    }
    const Vector3d up = analysis.ground.valid ? analysis.ground.up : upTowardCamera(analysis.cells, options.up);
    measureSteps(analysis.cells, options, up);
    judgeCells(analysis.cells, options);

    analysis.camera = estimatePinhole(scene);
    // A tenth of the vehicle's radius places its disc well enough; finer only costs time.
    const double finest = options.criteria == Criteria::Thesis ? 0.0 : 0.1 * options.vehicle_radius_m;
    // The landing decision on the elevation map; the thesis's criteria keep the cells' raster.
    if (options.criteria == Criteria::Landsite && analysis.ground.valid) {
        const DepthNoise noise =
            estimateDepthNoise(scene, options.disparity_noise_px, options.focal_baseline_pxm, analysis.camera);
        ElevationMapOptions map_options;
        map_options.resolution_m = options.vehicle_radius_m / kMapCellsPerRadius;
        map_options.max_height_m = analysis.ground.camera_height_m;
        buildElevationMap(scene, analysis.ground, noise, map_options, analysis.elevation, analysis.camera);
        evaluateFootprints(analysis.elevation, options, analysis.footprints);
        markMapHazards(scene, binning, analysis.ground, analysis.elevation, analysis.footprints, options.max_obstacle_m,
                       analysis.cells);
    } else {
        analysis.elevation = ElevationMap{};
        analysis.footprints = FootprintMap{};
    }
    analysis.map = rasterizeGround(analysis.cells, binning, analysis.ground, analysis.camera, finest);
    if (options.criteria == Criteria::Landsite) {
        findMapSites(analysis.elevation, analysis.footprints, analysis.ground, options, analysis.sites);
        locateSites(analysis.sites, analysis.camera, binning);
        analysis.nearest_miss.reset();
        if (analysis.sites.empty())
            analysis.nearest_miss = findNearestMiss(analysis.elevation, analysis.footprints, analysis.ground, options);
    } else {
        analysis.nearest_miss.reset();
        findLandingSites(analysis.map, options, analysis.sites);
        placeSites(analysis.sites, analysis.cells, analysis.options.cols, analysis.ground);
    }
    analysis.ground_support = groundSupport(analysis.elevation, analysis.footprints, scene.points.size());
    warnAboutVertical(analysis, analysis.warnings);
}

GridAnalysis analyzeScene(const Scene& scene, AnalysisOptions options) {
    GridAnalysis analysis;
    analyzeScene(scene, std::move(options), analysis);
    return analysis;
}

std::size_t analysisMemoryBytes(const Scene& scene, const AnalysisOptions& options) {
    constexpr std::size_t kBytesPerCell = 320;
    constexpr std::size_t kBytesPerPoint = 100;
    constexpr std::size_t kBytesPerPixel = 8;  // the image and the pixel-to-point index
    const std::size_t cells = static_cast<std::size_t>(std::max(options.rows, 0)) *
                              static_cast<std::size_t>(std::max(options.cols, 0));
    const std::size_t pixels = static_cast<std::size_t>(scene.width()) * static_cast<std::size_t>(scene.height());
    return cells * kBytesPerCell + scene.points.size() * kBytesPerPoint + pixels * kBytesPerPixel;
}

}  // namespace landsite
