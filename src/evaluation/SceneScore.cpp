#include "landsite/evaluation/SceneScore.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "landsite/core/RasterDisc.h"
#include "landsite/evaluation/CellTruth.h"

namespace landsite {

int SceneScore::falseSafeSites() const {
    return static_cast<int>(std::count_if(sites.begin(), sites.end(), [](const SiteScore& s) { return s.falseSafe(); }));
}

SceneJudge::SceneJudge(const Scene& scene, const GroundTruth& truth, const TruthLimits& limits)
    : scene_(scene), truth_(truth), limits_(limits), map_(truth) {
    limits_.check();
    clear_discs_ = map_.findClearDiscs(limits_, 0.1);
}

namespace {

// What the footprint map says at ground point g, into d.
void analyseFootprint(const GridAnalysis& analysis, const Eigen::Vector2d& g, double radius, DiscAnalysis& d) {
    const ElevationMap& em = analysis.elevation;
    const FootprintMap& fm = analysis.footprints;
    const std::ptrdiff_t at = em.indexAt(g);
    if (at < 0 || fm.size() != em.size()) return;
    d.on_map = true;
    const std::size_t k = static_cast<std::size_t>(at);
    d.map_clearance_m = fm.clearance_m[k];
    d.map_obstacle_distance_m = fm.obstacle_distance_m[k];
    d.p_safe = fm.p_safe[k];
    const Eigen::Vector2d c = (g - em.origin) / em.resolution_m;
    const double R = radius / em.resolution_m;
    std::map<std::string, int> by_reason;
    int total = 0;
    forEachPixelInDisc(c, R, [&](int x, int y) {
        ++total;
        if (x < 0 || y < 0 || x >= em.width || y >= em.height) {
            ++by_reason["unknown"];
            return;
        }
        for (const std::string& reason : mapReasonNames(fm.reasons[em.index(x, y)])) ++by_reason[reason];
    });
    for (const auto& [reason, count] : by_reason) d.map_reasons.emplace_back(reason, double(count) / std::max(1, total));
    std::sort(d.map_reasons.begin(), d.map_reasons.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
}

// How close the analysis came to a site at a disc: on the footprint map, the shares of the room and
// of the obstruction margin a site needs, plus p_safe; on the cells' raster, the safe share.
double judgedSafety(const DiscAnalysis& d, const TruthLimits& limits) {
    if (!d.on_map) return d.safe_share;
    return std::min(1.0, d.map_clearance_m / limits.vehicle_radius_m) +
           std::min(1.0, d.map_obstacle_distance_m / (limits.vehicle_radius_m + limits.margin_m)) + d.p_safe;
}

}  // namespace

SiteScore SceneJudge::judgeSite(const GridAnalysis& analysis, int rank, const Eigen::Vector2d& ground) const {
    SiteScore s;
    s.rank = rank;
    s.ground = ground;
    s.centre = analysis.ground.fromGround(ground);
    s.truth = map_.judgeDisc(map_.horizontal(s.centre), limits_);
    return s;
}

DiscAnalysis SceneJudge::analyseDisc(const GridAnalysis& analysis, const Eigen::Vector2d& place) const {
    DiscAnalysis d;
    d.place = place;
    const GroundMap& gm = analysis.map;
    if (!analysis.ground.valid || gm.size() == 0 || !(gm.resolution_m > 0)) {
        d.outside_share = 1;
        return d;
    }
    const Eigen::Vector2d g = analysis.ground.toGround(map_.groundPointAt(place));
    const double R = limits_.vehicle_radius_m / gm.resolution_m;
    const Eigen::Vector2d c = (g - gm.origin) / gm.resolution_m;
    const std::ptrdiff_t at_centre = gm.indexAt(g);
    if (at_centre >= 0) {
        const std::size_t k = static_cast<std::size_t>(at_centre);
        if (k < gm.clearance_m.size()) d.clearance_m = gm.clearance_m[k];
        if (k < gm.obstacle_distance_m.size()) d.obstacle_distance_m = gm.obstacle_distance_m[k];
    }
    std::map<std::string, int> by_reason;
    int total = 0, safe = 0, unsafe = 0, unknown = 0, outside = 0;
    forEachPixelInDisc(c, R, [&](int x, int y) {
        ++total;
        if (x < 0 || y < 0 || x >= gm.width || y >= gm.height) {
            ++outside;
            return;
        }
        const std::size_t k = gm.index(x, y);
        switch (gm.state[k]) {
        case GroundState::Safe: ++safe; return;
        case GroundState::Outside: ++outside; return;
        case GroundState::Unknown: ++unknown; break;
        case GroundState::Unsafe: ++unsafe; break;
        }
        const std::int32_t cell = gm.cell[k];
        if (cell >= 0 && static_cast<std::size_t>(cell) < analysis.cells.size())
            for (const std::string& reason : reasonNames(analysis.cells[static_cast<std::size_t>(cell)].reasons))
                ++by_reason[reason];
    });
    analyseFootprint(analysis, g, limits_.vehicle_radius_m, d);
    if (total == 0) return d;
    d.safe_share = double(safe) / total;
    d.unsafe_share = double(unsafe) / total;
    d.unknown_share = double(unknown) / total;
    d.outside_share = double(outside) / total;
    for (const auto& [reason, count] : by_reason) d.reasons.emplace_back(reason, double(count) / total);
    std::sort(d.reasons.begin(), d.reasons.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return d;
}

std::string DiscAnalysis::describe() const {
    auto pct = [](double share) { return std::to_string(static_cast<int>(std::lround(100 * share))) + " %"; };
    std::string text = "safe " + pct(safe_share) + ", unsafe " + pct(unsafe_share) + ", unknown " + pct(unknown_share);
    if (outside_share > 0) text += ", outside the map " + pct(outside_share);
    char room[96];
    if (std::isfinite(obstacle_distance_m))
        std::snprintf(room, sizeof room, "; clearance %.2f m, obstruction %.2f m away", clearance_m, obstacle_distance_m);
    else
        std::snprintf(room, sizeof room, "; clearance %.2f m, no obstruction", clearance_m);
    text += room;
    for (std::size_t i = 0; i < reasons.size(); ++i) text += (i == 0 ? "; " : ", ") + reasons[i].first + " " + pct(reasons[i].second);
    if (on_map) {
        char map[128];
        std::snprintf(map, sizeof map, "; map: clearance %.2f m, obstruction %.2f m away, p_safe %.4f", map_clearance_m,
                      map_obstacle_distance_m, p_safe);
        text += map;
        for (const auto& [reason, share] : map_reasons) text += ", " + reason + " " + pct(share);
    }
    return text;
}

// How near a height change a safe cell's point may lie (issue 9's measure of cells across edges).
constexpr double kEdgeDistance = 0.02;

SceneScore SceneJudge::score(const GridAnalysis& analysis) const {
    SceneScore out;
    const int rows = analysis.rows(), cols = analysis.cols();
    const std::vector<std::uint8_t> clear = trulyClearCells(truth_, analysis.binning, limits_.max_slope_deg);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const CellResult& cell = analysis.cell(r, c);
            const bool safe = cell.verdict == Verdict::Safe;
            const CellHazard h = cellHazard(scene_, truth_, analysis.binning.cell(r, c), limits_.max_slope_deg);
            const bool hazardous = h.hazardous(limits_.max_step_m, limits_.max_slope_deg);
            ++out.cells;
            out.safe_cells += safe;
            out.hazardous_cells += hazardous;
            out.false_safe_cells += safe && hazardous;
            out.safe_cells_at_edges +=
                safe && holdsAnEdge(scene_, truth_, analysis.binning.cell(r, c), kEdgeDistance, limits_.max_step_m);
            if (clear[static_cast<std::size_t>(r) * cols + c]) {
                ++out.clear_cells;
                out.clear_found += safe;
            }
        }
    for (const LandingSite& site : analysis.sites) {
        SiteScore s = judgeSite(analysis, site.rank, site.ground);
        s.p_safe = site.p_safe;
        if (!analysis.ground.valid) {  // no frame to place it by: its centre on its cell's plane
            s.centre = site.centroid;
            s.truth = map_.judgeDisc(map_.horizontal(s.centre), limits_);
        }
        out.sites.push_back(s);
    }
    out.clear_disc_exists = !clear_discs_.empty();
    for (const Eigen::Vector2d& place : clear_discs_) {
        DiscAnalysis d = analyseDisc(analysis, place);
        if (!out.best_clear_disc || judgedSafety(d, limits_) > judgedSafety(*out.best_clear_disc, limits_))
            out.best_clear_disc = std::move(d);
    }
    return out;
}

int pSafeBin(double p_safe) {
    int bin = 0;
    while (bin < 3 && p_safe >= kPSafeBinEdges[bin + 1]) ++bin;
    return bin;
}

void ScoreTotals::add(const SceneScore& s) {
    for (const SiteScore& site : s.sites) {
        const int bin = pSafeBin(site.p_safe);
        ++p_safe_sites[static_cast<std::size_t>(bin)];
        p_safe_clear[static_cast<std::size_t>(bin)] += site.truth.clear();
    }
    ++scenes;
    cells += s.cells;
    safe_cells += s.safe_cells;
    false_safe_cells += s.false_safe_cells;
    safe_cells_at_edges += s.safe_cells_at_edges;
    hazardous_cells += s.hazardous_cells;
    clear_cells += s.clear_cells;
    clear_found += s.clear_found;
    const int false_safe = s.falseSafeSites();
    sites += static_cast<int>(s.sites.size());
    false_safe_sites += false_safe;
    scenes_with_false_safe_site += false_safe > 0;
    scenes_with_clear_disc += s.clear_disc_exists;
    if (s.sites.empty()) {
        ++scenes_without_site;
        without_site_but_clear_disc += s.clear_disc_exists;
    } else {
        ++scenes_with_site;
        chosen_clear += s.chosenClear();
        with_site_but_no_clear_disc += !s.clear_disc_exists;
    }
}

}  // namespace landsite
