#include "landsite/render/ViewModel.h"

#include <algorithm>
#include <cmath>

#include "landsite/core/RasterDisc.h"
#include "landsite/core/Units.h"

namespace landsite {

double ColorScale::position(double value) const {
    if (!(max > min) || !std::isfinite(value)) return 0.0;
    return std::clamp((value - min) / (max - min), 0.0, 1.0);
}

std::optional<ColorScale> colorScale(ColorMode mode, const AnalysisOptions& options) {
    switch (mode) {
        case ColorMode::Slope:
            return ColorScale{"SLOPE", "DEG", 0.0, std::min(2.0 * options.max_slope_deg, 90.0),
                              options.max_slope_deg};
        case ColorMode::Neighbor:
            return ColorScale{"NEIGHBOR", "DEG", 0.0,
                              std::min(2.0 * options.max_neighbor_deg, 180.0),
                              options.max_neighbor_deg};
        case ColorMode::Kurtosis:
            // Excess kurtosis: 0 for Gaussian residuals, -1.2 for uniform ones, large for a few
            // outliers (a post, a cable) standing off an otherwise good plane.
            return ColorScale{"KURTOSIS", "", -2.0, 6.0, std::nullopt};
        case ColorMode::Threshold:
        case ColorMode::TopPicks:
        case ColorMode::Elevation:  // the map's layers scale with the data: mapLayerScale
        case ColorMode::PSafe:
        case ColorMode::Unseen: return std::nullopt;
    }
    return std::nullopt;
}

Rgba cellColor(ColorMode mode, const CellResult& cell, const AnalysisOptions& options,
               int pick_rank) {
    switch (mode) {
        case ColorMode::Threshold:
            return cell.verdict == Verdict::Safe     ? kSafeColor
                   : cell.verdict == Verdict::Unsafe ? kUnsafeColor
                                                     : kUnknownColor;
        case ColorMode::TopPicks:
            return pick_rank >= 1 && pick_rank <= kTopPickCount ? kPickColors[pick_rank - 1]
                                                                : kDimmedColor;
        case ColorMode::Elevation:
        case ColorMode::PSafe:
        case ColorMode::Unseen: return kNoTint;  // the map's squares carry the layer
        case ColorMode::Slope:
        case ColorMode::Neighbor:
        case ColorMode::Kurtosis: break;
    }
    std::optional<double> value;
    if (cell.has_plane) {
        if (mode == ColorMode::Slope) value = cell.slope_deg;
        if (mode == ColorMode::Neighbor) value = cell.neighbor_deg;
        if (mode == ColorMode::Kurtosis) value = cell.kurtosis;
    }
    if (!value || !std::isfinite(*value)) return kUnknownColor;
    return viridis(colorScale(mode, options)->position(*value));
}

std::vector<int> topPicks(const GridAnalysis& analysis) {
    std::vector<int> order(analysis.sites.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return analysis.sites[static_cast<std::size_t>(a)].rank < analysis.sites[static_cast<std::size_t>(b)].rank;
    });
    std::vector<int> picks;
    std::vector<std::pair<int, int>> taken;  // the picks' cells
    for (int k : order) {
        if (static_cast<int>(picks.size()) == kTopPickCount) break;
        const LandingSite& site = analysis.sites[static_cast<std::size_t>(k)];
        if (site.row < 0 || site.row >= analysis.rows() || site.col < 0 || site.col >= analysis.cols())
            continue;
        const std::pair<int, int> cell{site.row, site.col};
        if (std::find(taken.begin(), taken.end(), cell) != taken.end()) continue;
        taken.push_back(cell);
        picks.push_back(k);
    }
    return picks;
}

std::vector<int> cellsUnderDisc(const GroundMap& map, const Eigen::Vector2d& centre, double radius_m) {
    std::vector<int> cells;
    if (map.width <= 0 || map.height <= 0 || !(map.resolution_m > 0) || !(radius_m >= 0) ||
        map.state.size() != map.size() || map.cell.size() != map.size() || !centre.allFinite())
        return cells;
    // The map's pixel (x, y) has its centre at origin + resolution * (x, y): in pixels, the disc's
    // as RasterDisc takes it.
    forEachPixelInDisc((centre - map.origin) / map.resolution_m, radius_m / map.resolution_m, [&](int x, int y) {
        if (x < 0 || y < 0 || x >= map.width || y >= map.height) return;
        const std::size_t k = map.index(x, y);
        if (map.state[k] == GroundState::Safe && map.cell[k] >= 0) cells.push_back(map.cell[k]);
    });
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    return cells;
}

namespace {

// The cells a pick's highlight and ring lift are about: those under its disc, else its own.
std::vector<int> pickCells(const GridAnalysis& analysis, const LandingSite& site) {
    std::vector<int> cells = cellsUnderDisc(analysis.map, site.ground, analysis.options.vehicle_radius_m);
    const std::size_t total = analysis.cells.size();
    std::erase_if(cells, [&](int k) { return k < 0 || static_cast<std::size_t>(k) >= total; });
    if (cells.empty()) cells.push_back(site.row * analysis.cols() + site.col);
    return cells;
}

}  // namespace

std::vector<int> topPickRanks(const GridAnalysis& analysis) {
    std::vector<int> ranks(analysis.cells.size(), 0);
    int medal = 0;
    for (int k : topPicks(analysis)) {
        ++medal;
        for (int cell : pickCells(analysis, analysis.sites[static_cast<std::size_t>(k)]))
            if (static_cast<std::size_t>(cell) < ranks.size() && ranks[static_cast<std::size_t>(cell)] == 0)
                ranks[static_cast<std::size_t>(cell)] = medal;
    }
    return ranks;
}

double planeLiftM(const CellResult& cell) {
    return std::isfinite(cell.rms_m) && cell.rms_m > 0 ? std::min(3.0 * cell.rms_m, 0.1) : 0.0;
}

double ringLiftM(const LandingSite& site, double radius_m, std::span<const CellResult> cells,
                 std::span<const int> under) {
    constexpr double kClearance = 0.01;
    double standing = std::isfinite(site.roughness_m) ? std::max(site.roughness_m, 0.0) : 0.0;
    for (int k : under)
        if (k >= 0 && static_cast<std::size_t>(k) < cells.size() && cells[static_cast<std::size_t>(k)].has_plane)
            standing = std::max(standing, planeLiftM(cells[static_cast<std::size_t>(k)]));
    const double slope = std::isfinite(site.slope_deg) ? std::clamp(site.slope_deg, 0.0, 45.0) : 0.0;
    const double rise = std::max(radius_m, 0.0) * std::tan(radians(slope));
    return kClearance + standing + rise;
}

namespace {

// Where the 2D view puts camera-frame point p: image pixel coordinates (x, y) = (column, row), as
// PickRing::pixels; nullopt behind the camera.
std::optional<Eigen::Vector2d> imagePointOf(const PinholeModel& camera, const Eigen::Vector3d& p) {
    const std::optional<Eigen::Vector2d> pixel = camera.project(p);
    if (!pixel || !pixel->allFinite()) return std::nullopt;
    return Eigen::Vector2d(pixel->y(), pixel->x());  // project gives (row, column)
}

// The ring of `radius` about `site` as both views draw it, lifted `lift_m` for 3D; pixels through
// the camera model for 2D (none when part of it is behind the camera).
PickRing ringAbout(const GridAnalysis& analysis, const LandingSite& site, double radius, double lift_m, int segments) {
    const GroundFrame& ground = analysis.ground;
    PickRing ring;
    ring.radius_m = radius;
    ring.lift_m = lift_m;
    const std::vector<Eigen::Vector3d> edge = siteRing(site, radius, ground, segments);
    ring.points.reserve(edge.size());
    for (const Eigen::Vector3d& p : edge) ring.points.push_back(p + lift_m * ground.up);
    if (analysis.camera.valid) {
        ring.pixels.reserve(edge.size());
        for (const Eigen::Vector3d& p : edge) {
            const std::optional<Eigen::Vector2d> pixel = imagePointOf(analysis.camera, p);
            if (!pixel) {
                ring.pixels.clear();  // a ring cut by the image plane: no half ellipse
                break;
            }
            ring.pixels.push_back(*pixel);
        }
    }
    return ring;
}

// The nearest miss as a site, for the ring's geometry and lift.
LandingSite missAsSite(const NearestMiss& miss) {
    LandingSite site;
    site.row = site.col = -1;
    site.ground = miss.ground;
    site.centroid = miss.centre;
    site.slope_deg = miss.slope_deg;
    site.roughness_m = 0;
    return site;
}

}  // namespace

std::vector<PickRing> pickRings(const GridAnalysis& analysis, int segments) {
    std::vector<PickRing> rings;
    const double radius = analysis.options.vehicle_radius_m;
    if (!analysis.ground.valid || !(radius > 0) || segments < 3) return rings;
    for (int k : topPicks(analysis)) {
        const LandingSite& site = analysis.sites[static_cast<std::size_t>(k)];
        const double lift = ringLiftM(site, radius, analysis.cells, pickCells(analysis, site));
        PickRing ring = ringAbout(analysis, site, radius, lift, segments);
        ring.rank = static_cast<int>(rings.size()) + 1;
        ring.color = kPickColors[ring.rank - 1];
        ring.site = k;
        rings.push_back(std::move(ring));
    }
    return rings;
}

std::vector<PickRing> missRings(const GridAnalysis& analysis, int segments) {
    std::vector<PickRing> rings;
    const double radius = analysis.options.vehicle_radius_m;
    if (!analysis.nearest_miss || !analysis.ground.valid || !(radius > 0) || segments < 3) return rings;
    const NearestMiss& miss = *analysis.nearest_miss;
    const LandingSite site = missAsSite(miss);
    const double lift = ringLiftM(site, radius, analysis.cells, pickCells(analysis, site));
    std::vector<double> radii{radius};
    if (miss.failed == SiteTest::Margin) radii.push_back(radius + analysis.options.margin_m);
    for (double r : radii) {
        PickRing ring = ringAbout(analysis, site, r, lift, segments);
        ring.rank = 0;
        ring.color = kMissColor;
        ring.site = -1;
        rings.push_back(std::move(ring));
    }
    return rings;
}

namespace {

// The map cell of side `side` about ground `centre` at `height_m`, as both views draw it.
GroundMark squareOnGround(const GridAnalysis& analysis, const Eigen::Vector2d& centre, double height_m, double side,
                          const Rgba& color) {
    // Over the cloud and the planes under it, as the rings are, but below the rings.
    constexpr double kLift = 0.01;
    static constexpr double kCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const GroundFrame& ground = analysis.ground;
    GroundMark mark;
    mark.color = color;
    mark.has_pixels = analysis.camera.valid;
    for (int c = 0; c < 4; ++c) {
        const Eigen::Vector2d g = centre + 0.5 * side * Eigen::Vector2d(kCorner[c][0], kCorner[c][1]);
        const Eigen::Vector3d p = ground.fromGround(g, height_m);
        mark.corners[static_cast<std::size_t>(c)] = p + kLift * ground.up;
        if (!mark.has_pixels) continue;
        const std::optional<Eigen::Vector2d> pixel = imagePointOf(analysis.camera, p);
        if (pixel)
            mark.pixels[static_cast<std::size_t>(c)] = *pixel;
        else
            mark.has_pixels = false;
    }
    return mark;
}

// -log10(1 - p), "nines": 2 is 0.99; capped at 4 (0.9999), past which no colour tells them apart.
double nines(double p_safe) { return std::clamp(-std::log10(std::max(1.0 - p_safe, 1e-4)), 0.0, 4.0); }

// The value a map cell shows in a map layer, NaN where it has none.
double mapLayerValue(const GridAnalysis& analysis, ColorMode mode, std::size_t k) {
    const ElevationMap& map = analysis.elevation;
    const FootprintMap& f = analysis.footprints;
    if (mode == ColorMode::Elevation) return 100.0 * map.mean_m[k];  // NaN where unknown
    if (mode == ColorMode::PSafe) return f.has_plane[k] ? nines(f.p_safe[k]) : std::nan("");
    return std::nan("");
}

}  // namespace

std::vector<GroundMark> blockingMarks(const GridAnalysis& analysis) {
    std::vector<GroundMark> marks;
    if (!analysis.nearest_miss || !analysis.ground.valid) return marks;
    marks.reserve(analysis.nearest_miss->blocking.size());
    for (const BlockingCell& cell : analysis.nearest_miss->blocking)
        marks.push_back(squareOnGround(analysis, cell.ground, cell.height_m, analysis.elevation.resolution_m,
                                       missReasonColor(cell.reasons)));
    return marks;
}

std::optional<ColorScale> mapLayerScale(const GridAnalysis& analysis, ColorMode mode) {
    if (mode == ColorMode::PSafe)
        return ColorScale{"P SAFE", "NINES", 0.0, 4.0, nines(analysis.options.confidence)};
    if (mode != ColorMode::Elevation) return std::nullopt;
    // The middle 96 % of the known heights, so that one tall thing does not wash out the ground;
    // at least two obstacle limits of range, so that level ground under noise is not a rainbow.
    std::vector<float> heights;
    for (float h : analysis.elevation.mean_m)
        if (std::isfinite(h)) heights.push_back(h);
    double lo = 0, hi = 0;
    if (!heights.empty()) {
        const auto at = [&](double q) {
            auto nth = heights.begin() + static_cast<std::ptrdiff_t>(q * (heights.size() - 1));
            std::nth_element(heights.begin(), nth, heights.end());
            return 100.0 * *nth;
        };
        lo = at(0.02);
        hi = at(0.98);
    }
    hi = std::max(hi, lo + 200.0 * analysis.options.max_obstacle_m);
    return ColorScale{"HEIGHT", "CM", std::floor(lo), std::ceil(hi), std::nullopt};
}

std::vector<GroundMark> mapLayerMarks(const GridAnalysis& analysis, ColorMode mode, const ColorScale* scale) {
    std::vector<GroundMark> marks;
    const ElevationMap& map = analysis.elevation;
    const FootprintMap& f = analysis.footprints;
    if (!isMapLayer(mode) || !analysis.ground.valid || map.size() == 0 || f.size() != map.size()) return marks;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const std::size_t k = map.index(x, y);
            Rgba color;
            if (mode == ColorMode::Unseen) {
                if (map.known(k) && map.in_view[k] && !map.filled[k]) continue;
                color = map.filled[k] && map.in_view[k] ? kFilledColor : kUnseenColor;
            } else {
                const double value = mapLayerValue(analysis, mode, k);
                if (!std::isfinite(value) || !scale) continue;
                color = viridis(scale->position(value));
            }
            // Where the map holds no height, the footprint's plane or the ground plane stands in.
            const double height = std::isfinite(map.mean_m[k]) ? map.mean_m[k]
                                  : f.has_plane[k]              ? f.plane_height_m[k]
                                                                : 0.0;
            marks.push_back(squareOnGround(analysis, map.centre(x, y), height, map.resolution_m, color));
        }
    return marks;
}

namespace {

// A map layer's legend: its gradient, or for Unseen its two swatches.
ColorBar mapLayerBar(ColorMode mode, const std::optional<ColorScale>& scale) {
    ColorBar bar;
    if (scale) {
        bar.title = scale->title + " (" + scale->unit + ")";
        bar.scale = scale;
        return bar;
    }
    bar.title = mode == ColorMode::Unseen ? "MAP" : "NO MAP";
    if (mode == ColorMode::Unseen) bar.swatches = {{"UNSEEN", kUnseenColor}, {"FILLED GAP", kFilledColor}};
    return bar;
}

// Top picks with no site: the miss's circle and the reasons its marks show, gravest first.
ColorBar missColorBar(const std::vector<GroundMark>& marks) {
    ColorBar bar;
    bar.title = "NO SITE";
    bar.swatches.push_back({"NEAREST MISS", kMissColor});
    for (std::uint8_t bit : {kMapObstruction, kMapSteep, kMapUneven, kMapOffGround, kMapUnknown}) {
        const Rgba color = missReasonColor(bit);
        if (std::any_of(marks.begin(), marks.end(), [&](const GroundMark& m) { return m.color == color; }))
            bar.swatches.push_back({missReasonLabel(bit), color});
    }
    return bar;
}

ColorBar colorBarFor(ColorMode mode, const AnalysisOptions& options) {
    ColorBar bar;
    if (auto scale = colorScale(mode, options)) {
        bar.title = scale->unit.empty() ? scale->title : scale->title + " (" + scale->unit + ")";
        bar.scale = std::move(scale);
        bar.swatches.push_back({"NO DATA", kUnknownColor});
        return bar;
    }
    if (mode == ColorMode::Threshold) {
        bar.title = "VERDICT";
        bar.swatches = {{"SAFE", kSafeColor}, {"UNSAFE", kUnsafeColor}, {"UNKNOWN", kUnknownColor}};
    } else {
        bar.title = "TOP PICKS";
        bar.swatches = {{"1ST", kPickColors[0]},
                        {"2ND", kPickColors[1]},
                        {"3RD", kPickColors[2]},
                        {"OTHER", kDimmedColor}};
    }
    return bar;
}

}  // namespace

bool sameViewModel(const ViewState& a, const ViewState& b) {
    return a.mode == b.mode && a.color == b.color && a.overlay3d == b.overlay3d && a.show_planes == b.show_planes &&
           a.selection == b.selection;
}

ViewModel buildViewModel(const GridAnalysis& analysis, const ViewState& view) {
    ViewModel model;
    model.rows = analysis.rows();
    model.cols = analysis.cols();
    const std::vector<int> ranks = topPickRanks(analysis);
    const std::size_t expected = static_cast<std::size_t>(std::max(model.rows, 0)) *
                                 static_cast<std::size_t>(std::max(model.cols, 0));
    const std::size_t n = std::min(analysis.cells.size(), expected);
    model.cells.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const CellResult& cell = analysis.cells[k];
        CellView v;
        v.index = static_cast<int>(k);
        v.id = {static_cast<int>(k) / model.cols, static_cast<int>(k) % model.cols};
        v.pixels = cell.pixels;
        v.pick_rank = ranks[k];
        v.fill = cellColor(view.color, cell, analysis.options, v.pick_rank);
        v.selected = view.selection.count(v.id) > 0;
        v.has_plane = cell.has_plane;
        model.cells.push_back(v);
    }
    for (const CellView& v : model.cells) {
        if (view.mode == ViewMode::View2D && view.overlay3d && v.selected)
            model.overlay_cells.push_back(v.index);
        // A map layer's squares lie on the ground the planes would cover: only selected planes stay.
        if (view.mode == ViewMode::View3D && view.show_planes && v.has_plane && (!isMapLayer(view.color) || v.selected))
            model.plane_cells.push_back(v.index);
    }
    model.bar = colorBarFor(view.color, analysis.options);
    if (view.color == ColorMode::TopPicks) {
        model.rings = pickRings(analysis);
        if (model.rings.empty() && analysis.nearest_miss) {
            model.rings = missRings(analysis);
            model.marks = blockingMarks(analysis);
            model.bar = missColorBar(model.marks);
        }
    }
    if (isMapLayer(view.color)) {
        const std::optional<ColorScale> scale = mapLayerScale(analysis, view.color);
        model.marks = mapLayerMarks(analysis, view.color, scale ? &*scale : nullptr);
        model.bar = mapLayerBar(view.color, scale);
    }
    return model;
}

}  // namespace landsite
