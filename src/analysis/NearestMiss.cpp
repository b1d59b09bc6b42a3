#include "landsite/analysis/NearestMiss.h"

#include <cmath>

#include "landsite/analysis/LandingSites.h"

namespace landsite {

const char* toString(SiteTest test) {
    switch (test) {
        case SiteTest::Room: return "room";
        case SiteTest::Margin: return "margin";
        case SiteTest::Confidence: return "confidence";
        case SiteTest::OwnPlane: return "own_plane";
        case SiteTest::View: return "view";
    }
    return "?";
}

namespace {

// A checkSite hazard reaches half a cell's diagonal past its radius; so do these.
constexpr double kReach = 0.7071;

struct Ranked {
    int stage = -1;  // how many tests passed
    double measure = 0;
    double distance = 0;
    std::size_t cell = 0;
    bool betterThan(const Ranked& other) const {
        if (stage != other.stage) return stage > other.stage;
        if (measure != other.measure) return measure > other.measure;
        if (distance != other.distance) return distance < other.distance;
        return cell < other.cell;
    }
};

Eigen::Vector3d centreOnPlane(const ElevationMap& map, const FootprintMap& f, const GroundFrame& frame, int x, int y) {
    const std::size_t k = map.index(x, y);
    return frame.fromGround(map.centre(x, y), f.has_plane[k] ? double(f.plane_height_m[k]) : 0.0);
}

// The cell's height where the vehicle meets it: its points' mean, or (unknown) the miss's plane.
double blockingHeight(const ElevationMap& map, const FootprintMap& f, std::size_t at, int dx, int dy,
                      std::size_t k) {
    if (std::isfinite(map.mean_m[k])) return map.mean_m[k];
    if (!f.has_plane[at]) return 0.0;
    const double res = map.resolution_m;
    return f.plane_height_m[at] + res * (f.gradient_u[at] * dx + f.gradient_v[at] * dy);
}

void addBlocking(const ElevationMap& map, const FootprintMap& f, NearestMiss& miss, std::size_t cell,
                 std::uint8_t reasons) {
    const std::size_t at = map.index(miss.x, miss.y);
    const int x = static_cast<int>(cell % static_cast<std::size_t>(map.width));
    const int y = static_cast<int>(cell / static_cast<std::size_t>(map.width));
    miss.blocking.push_back({x, y, map.centre(x, y), blockingHeight(map, f, at, x - miss.x, y - miss.y, cell), reasons});
}

// Under the disc every reason blocks (the clearance); out to radius + margin, obstructions.
void collectRoomAndMargin(const ElevationMap& map, const FootprintMap& f, const AnalysisOptions& options,
                          NearestMiss& miss) {
    const double res = map.resolution_m;
    const double disc = options.vehicle_radius_m / res + kReach;
    const double outer = (options.vehicle_radius_m + options.margin_m) / res + kReach;
    const int reach = static_cast<int>(std::ceil(outer));
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const int x = miss.x + dx, y = miss.y + dy;
            if (x < 0 || y < 0 || x >= map.width || y >= map.height) continue;
            const double d2 = double(dx) * dx + double(dy) * dy;
            const std::size_t k = map.index(x, y);
            const std::uint8_t reasons = d2 <= disc * disc    ? f.reasons[k]
                                         : d2 <= outer * outer ? std::uint8_t(f.reasons[k] & kMapObstruction)
                                                               : std::uint8_t(0);
            if (reasons) addBlocking(map, f, miss, k, reasons);
        }
}

}  // namespace

std::optional<NearestMiss> findNearestMiss(const ElevationMap& map, const FootprintMap& f, const GroundFrame& frame,
                                           const AnalysisOptions& options) {
    if (f.size() == 0 || f.size() != map.size()) return std::nullopt;
    const double radius = options.vehicle_radius_m, keep_away = radius + options.margin_m;
    Ranked best;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const int x = static_cast<int>(k % static_cast<std::size_t>(f.width));
        const int y = static_cast<int>(k / static_cast<std::size_t>(f.width));
        Ranked r{0, f.clearance_m[k], map.centre(x, y).norm(), k};
        if (f.clearance_m[k] >= radius) r = {1, f.obstacle_distance_m[k], r.distance, k};
        if (r.stage == 1 && f.obstacle_distance_m[k] >= keep_away) r = {2, f.p_safe[k], r.distance, k};
        if (r.stage == 2 && f.p_safe[k] >= options.confidence) {
            r.stage = 3;
            if (!best.betterThan(r)) {  // the costly checks only where they can matter
                if (checkSite(map, f, x, y, options).ok) {
                    r.stage = 4;
                    if (discInView(map, frame, centreOnPlane(map, f, frame, x, y), map.centre(x, y), radius))
                        return std::nullopt;  // every test passed: findMapSites has a site
                }
            }
        }
        if (r.betterThan(best)) best = r;
    }

    NearestMiss miss;
    miss.failed = static_cast<SiteTest>(best.stage);
    const std::size_t k = best.cell;
    miss.x = static_cast<int>(k % static_cast<std::size_t>(f.width));
    miss.y = static_cast<int>(k / static_cast<std::size_t>(f.width));
    miss.ground = map.centre(miss.x, miss.y);
    miss.centre = centreOnPlane(map, f, frame, miss.x, miss.y);
    miss.clearance_m = f.clearance_m[k];
    miss.obstacle_distance_m = f.obstacle_distance_m[k];
    miss.p_safe = f.p_safe[k];
    miss.slope_deg = f.slope_deg[k];
    miss.slope_sigma_deg = f.slope_sigma_deg[k];
    if (miss.failed == SiteTest::OwnPlane) {
        std::vector<FlaggedCell> flagged;
        miss.own_plane_reasons = checkSite(map, f, miss.x, miss.y, options, &flagged).reasons;
        for (const FlaggedCell& c : flagged) addBlocking(map, f, miss, c.cell, c.reasons);
    } else if (miss.failed != SiteTest::View) {
        collectRoomAndMargin(map, f, options, miss);
    }
    return miss;
}

}  // namespace landsite
