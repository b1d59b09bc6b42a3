#include "landsite/analysis/LandingSites.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "landsite/analysis/DistanceTransform.h"
#include "landsite/analysis/ElevationMap.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {

// Sliding maximum over windows of 2 half + 1 along a line of n values read with `stride`
// (van Herk / Gil-Werman): block-wise prefix and suffix maxima, three comparisons per value
// whatever the window. `prefix` and `suffix` are scratch of n entries.
void slidingMax(const float* in, std::ptrdiff_t stride, int n, int half, float* out, std::vector<float>& prefix,
                std::vector<float>& suffix) {
    const int w = 2 * half + 1;
    for (int x = 0; x < n; ++x) {
        const float v = in[x * stride];
        prefix[static_cast<std::size_t>(x)] = (x % w == 0) ? v : std::max(prefix[static_cast<std::size_t>(x - 1)], v);
    }
    for (int x = n - 1; x >= 0; --x) {
        const float v = in[x * stride];
        suffix[static_cast<std::size_t>(x)] =
            (x == n - 1 || (x + 1) % w == 0) ? v : std::max(suffix[static_cast<std::size_t>(x + 1)], v);
    }
    for (int x = 0; x < n; ++x) {
        const int lo = std::max(0, x - half), hi = std::min(n - 1, x + half);
        // [lo, hi] spans at most two blocks: the suffix of lo's and the prefix of hi's.
        const float m = (lo / w == hi / w) ? [&] {
            float b = in[lo * stride];
            for (int k = lo + 1; k <= hi; ++k) b = std::max(b, in[k * stride]);
            return b;
        }()
                                           : std::max(suffix[static_cast<std::size_t>(lo)], prefix[static_cast<std::size_t>(hi)]);
        out[x * stride] = m;
    }
}

// The largest of `values` over the safe pixels in the (2 half + 1)-pixel square about each pixel:
// the worst slope or roughness the vehicle's disc can stand on. Separable, rows then columns.
std::vector<float> safeSquareMax(const GroundMap& map, const std::vector<float>& values, int half) {
    const int w = map.width, h = map.height;
    std::vector<float> safe(map.size(), 0.0f), across(map.size(), 0.0f), out(map.size(), 0.0f);
    for (std::size_t k = 0; k < map.size(); ++k)
        if (map.state[k] == GroundState::Safe) safe[k] = values[k];
    std::vector<float> prefix(static_cast<std::size_t>(std::max(w, h))), suffix(prefix.size());
    for (int y = 0; y < h; ++y)
        slidingMax(safe.data() + map.index(0, y), 1, w, half, across.data() + map.index(0, y), prefix, suffix);
    for (int x = 0; x < w; ++x)
        slidingMax(across.data() + x, w, h, half, out.data() + x, prefix, suffix);
    return out;
}

}  // namespace

bool discInView(const ElevationMap& map, const GroundFrame& frame, const Eigen::Vector3d& centre_point,
                const Eigen::Vector2d& centre, double radius) {
    if (!map.camera.valid || map.image_width <= 0 || !frame.valid) return true;
    const double height = frame.heightOf(centre_point);
    constexpr int kRim = 32;
    for (int k = 0; k < kRim; ++k) {
        const double a = 2.0 * kPi * k / kRim;
        const auto pixel =
            map.camera.project(frame.fromGround(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)), height));
        if (!pixel || pixel->x() < 0.5 || pixel->y() < 0.5 || pixel->x() > map.image_height - 1.5 ||
            pixel->y() > map.image_width - 1.5)
            return false;
    }
    return true;
}

double siteScore(double clearance_m, double slope_deg, double roughness_m, double distance_m, double resolution_m,
                 const AnalysisOptions& options) {
    const double radius = options.criteria == Criteria::Thesis ? resolution_m : options.vehicle_radius_m;
    const double room = std::min(clearance_m, 3.0 * radius);
    return room / ((1.0 + slope_deg / options.max_slope_deg) * (1.0 + roughness_m / options.max_residual_m) *
                   (1.0 + distance_m / (4.0 * radius)));
}

void findLandingSites(const GroundMap& map, const AnalysisOptions& options, std::vector<LandingSite>& sites) {
    sites.clear();
    if (map.size() == 0 || options.max_sites == 0) return;
    const bool thesis = options.criteria == Criteria::Thesis;
    const double radius = thesis ? 0.0 : options.vehicle_radius_m;
    const double keep_away = thesis ? 0.0 : options.vehicle_radius_m + options.margin_m;
    const int half = std::max(0, static_cast<int>(std::floor(radius / map.resolution_m)));
    const std::vector<float> slope = safeSquareMax(map, map.slope_deg, half);
    const std::vector<float> roughness = safeSquareMax(map, map.roughness_m, half);

    struct Candidate {
        double score;
        std::uint32_t pixel;
    };
    std::vector<Candidate> candidates;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const std::size_t k = map.index(x, y);
            if (map.state[k] != GroundState::Safe || map.clearance_m[k] < radius ||
                map.obstacle_distance_m[k] < keep_away)
                continue;
            const double distance = map.centre(x, y).norm();
            candidates.push_back({siteScore(map.clearance_m[k], slope[k], roughness[k], distance, map.resolution_m, options),
                                  static_cast<std::uint32_t>(k)});
        }
    // Best first; ties in raster order, so the ranking depends on nothing else.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        if (a.score != b.score) return a.score > b.score;
        return a.pixel < b.pixel;
    });

    // Distinct places: two sites are at least two vehicle radii apart (under the thesis's
    // criteria, which have no vehicle, six pixels: two cells).
    const double apart = thesis ? 6.0 * map.resolution_m : 2.0 * radius;
    for (const Candidate& candidate : candidates) {
        if (static_cast<int>(sites.size()) >= options.max_sites) break;
        const int x = static_cast<int>(candidate.pixel % static_cast<std::uint32_t>(map.width));
        const int y = static_cast<int>(candidate.pixel / static_cast<std::uint32_t>(map.width));
        const Eigen::Vector2d centre = map.centre(x, y);
        const bool near_better = std::any_of(sites.begin(), sites.end(), [&](const LandingSite& s) {
            return (s.ground - centre).norm() < apart;
        });
        if (near_better) continue;
        const std::size_t k = candidate.pixel;
        LandingSite site;
        site.rank = static_cast<int>(sites.size()) + 1;
        const std::int32_t cell = map.cell[k];
        site.ground = centre;
        site.clearance_m = map.clearance_m[k];
        site.obstacle_distance_m = map.obstacle_distance_m[k];
        site.distance_m = centre.norm();
        site.slope_deg = slope[k];
        site.roughness_m = roughness[k];
        site.score = candidate.score;
        site.row = site.col = -1;  // ground no cell of the newest frame covers (a memory's)
        if (cell >= 0 && map.grid_cols > 0) {
            site.row = cell / map.grid_cols;
            site.col = cell % map.grid_cols;
        }
        if (thesis) {
            site.reasons.emplace_back("safe_cell");
        } else {
            site.reasons.emplace_back("clear_disc");
            site.reasons.emplace_back("obstacle_free_margin");
        }
        if (site.slope_deg <= 0.5 * options.max_slope_deg) site.reasons.emplace_back("level");
        if (site.roughness_m <= 0.5 * options.max_residual_m) site.reasons.emplace_back("smooth");
        if (site.distance_m <= std::max(radius, map.resolution_m)) site.reasons.emplace_back("below_vehicle");
        sites.push_back(std::move(site));
    }
}

void findMapSites(const ElevationMap& map, const FootprintMap& footprints, const GroundFrame& frame,
                  const AnalysisOptions& options, std::vector<LandingSite>& sites) {
    sites.clear();
    if (footprints.size() == 0 || options.max_sites == 0) return;
    const double radius = options.vehicle_radius_m, keep_away = radius + options.margin_m;
    const double res = footprints.resolution_m;
    struct Candidate {
        double score;
        std::uint32_t cell;
    };
    std::vector<Candidate> candidates;
    for (std::size_t k = 0; k < footprints.size(); ++k) {
        if (footprints.clearance_m[k] < radius || footprints.obstacle_distance_m[k] < keep_away ||
            !(footprints.p_safe[k] >= options.confidence))
            continue;
        const int x = static_cast<int>(k % static_cast<std::size_t>(footprints.width));
        const int y = static_cast<int>(k / static_cast<std::size_t>(footprints.width));
        const double score = siteScore(footprints.clearance_m[k], footprints.slope_deg[k], footprints.roughness_m[k],
                                       map.centre(x, y).norm(), res, options);
        candidates.push_back({score, static_cast<std::uint32_t>(k)});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        if (a.score != b.score) return a.score > b.score;
        return a.cell < b.cell;
    });
    for (const Candidate& candidate : candidates) {
        if (static_cast<int>(sites.size()) >= options.max_sites) break;
        const std::size_t k = candidate.cell;
        const int x = static_cast<int>(k % static_cast<std::size_t>(footprints.width));
        const int y = static_cast<int>(k / static_cast<std::size_t>(footprints.width));
        const Eigen::Vector2d centre = map.centre(x, y);
        if (std::any_of(sites.begin(), sites.end(),
                        [&](const LandingSite& s) { return (s.ground - centre).norm() < 2.0 * radius; }))
            continue;
        const Eigen::Vector3d centroid = frame.fromGround(centre, footprints.plane_height_m[k]);
        const SiteCheck check = checkSite(map, footprints, x, y, options);
        if (!check.ok || !discInView(map, frame, centroid, centre, radius)) continue;
        LandingSite site;
        site.rank = static_cast<int>(sites.size()) + 1;
        site.row = site.col = -1;
        site.ground = centre;
        site.centroid = centroid;
        site.clearance_m = footprints.clearance_m[k];
        site.obstacle_distance_m = footprints.obstacle_distance_m[k];
        site.distance_m = centre.norm();
        site.slope_deg = footprints.slope_deg[k];
        site.slope_sigma_deg = footprints.slope_sigma_deg[k];
        site.roughness_m = footprints.roughness_m[k];
        site.score = candidate.score;
        site.p_safe = check.p_safe;
        site.deviation_m = check.deviation_m;
        site.deviation_sigma_m = check.deviation_sigma_m;
        site.unknown_share = check.unknown_share;
        site.reasons = {"clear_disc", "obstacle_free_margin", "confident"};
        if (site.slope_deg <= 0.5 * options.max_slope_deg) site.reasons.emplace_back("level");
        if (site.roughness_m <= 0.5 * options.max_residual_m) site.reasons.emplace_back("smooth");
        if (site.distance_m <= radius) site.reasons.emplace_back("below_vehicle");
        sites.push_back(std::move(site));
    }
}

std::vector<LandingSite> findLandingSites(const GroundMap& map, const AnalysisOptions& options) {
    std::vector<LandingSite> sites;
    findLandingSites(map, options, sites);
    return sites;
}

void placeSites(std::span<LandingSite> sites, std::span<const CellResult> cells, int cols, const GroundFrame& frame) {
    for (LandingSite& site : sites) {
        const Eigen::Vector3d foot = frame.fromGround(site.ground);
        site.centroid = foot;
        if (site.row < 0 || site.col < 0 || site.col >= cols) continue;
        const std::size_t k = static_cast<std::size_t>(site.row) * cols + site.col;
        if (k >= cells.size()) continue;
        const CellResult& cell = cells[k];
        const double along = cell.normal.dot(frame.up);
        // A plane within 25 degrees or so of the vertical cannot be under a site anyway.
        if (!cell.has_plane || std::abs(along) < 0.2) continue;
        site.centroid = foot + (cell.normal.dot(cell.centroid - foot) / along) * frame.up;
    }
}

std::vector<Eigen::Vector3d> siteRing(const LandingSite& site, double radius_m, const GroundFrame& frame,
                                      int segments) {
    std::vector<Eigen::Vector3d> ring;
    ring.reserve(static_cast<std::size_t>(std::max(segments, 0)));
    const double height = frame.heightOf(site.centroid);
    for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * kPi * k / segments;
        ring.push_back(frame.fromGround(site.ground + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)), height));
    }
    return ring;
}

}  // namespace landsite
