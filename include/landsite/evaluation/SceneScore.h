#pragma once
// How right one analysis of a synthetic scene is, judged against the scene's ground truth: per cell
// (false safe ground, truly clear ground found) and per landing site (is the vehicle's disc truly
// clear where the analysis put it). docs/accuracy.md gives the definitions and the measured rates.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Scene.h"
#include "landsite/evaluation/GroundTruthMap.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite {

struct SiteScore {
    int rank = 0;
    Eigen::Vector2d ground = Eigen::Vector2d::Zero();  // the analysis's ground frame (LandingSite::ground)
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame, on the estimated ground plane
    DiscTruth truth;                                   // the vehicle's disc there
    double p_safe = 1;                                 // what the analysis said (LandingSite::p_safe)
    bool falseSafe() const { return !truth.clear(); }
};

// What the analysis's ground map holds under a truly clear disc: why it gave no site there.
struct DiscAnalysis {
    Eigen::Vector2d place = Eigen::Vector2d::Zero();  // the disc's centre, truth's horizontal frame
    double safe_share = 0, unsafe_share = 0, unknown_share = 0, outside_share = 0;  // of its area
    // The ground map at the centre: room to the nearest ground that is not safe, and to the nearest
    // obstruction (a site needs the vehicle's radius, and the radius plus the margin).
    double clearance_m = 0, obstacle_distance_m = 0;
    // Of the area under unsafe or unknown cells, the share each reason (reasonNames) covers.
    std::vector<std::pair<std::string, double>> reasons;
    // The elevation map's footprint there (FootprintMap.h), which the sites come from: its
    // clearance, obstruction distance and p_safe at the centre, and the share of the disc's map
    // cells each MapReason blocks.
    bool on_map = false;
    double map_clearance_m = 0, map_obstacle_distance_m = 0, p_safe = 0;
    std::vector<std::pair<std::string, double>> map_reasons;
    // "safe 71 %, unsafe 7 %, unknown 22 %; clearance 0.31 m, obstruction 0.52 m away; too_few_points 22 %, ..."
    std::string describe() const;
};

struct SceneScore {
    // Cells.
    int cells = 0;
    int safe_cells = 0;
    int false_safe_cells = 0;  // called safe; the true surface under their points is hazardous (CellTruth.h)
    int safe_cells_at_edges = 0;  // called safe; a point within 2 cm of a true height change over max_step
    int hazardous_cells = 0;   // truly hazardous under their points, whatever the verdict
    int clear_cells = 0;       // truly clear (trulyClearCells)
    int clear_found = 0;       // of those, called safe
    // Sites, best first (analysis.sites).
    std::vector<SiteScore> sites;
    bool clear_disc_exists = false;  // a truly clear disc of the vehicle's radius lies somewhere in view
    // With a truly clear disc in view: of the truly clear discs, the one the analysis judged most
    // safe, and what it judged there. Says why "no site" was wrong when it was.
    std::optional<DiscAnalysis> best_clear_disc;

    int falseSafeSites() const;
    bool chosenClear() const { return !sites.empty() && sites.front().truth.clear(); }
};

// The truth of one scene, made once and asked about any number of analyses of it (the same grid or
// not): the raster of the true surface and whether a truly clear disc exists.
class SceneJudge {
public:
    // `scene` and `truth` must outlive the judge. Throws OptionsError for bad limits.
    SceneJudge(const Scene& scene, const GroundTruth& truth, const TruthLimits& limits);

    SceneScore score(const GridAnalysis& analysis) const;
    // The truth at a site's ground centre (LandingSite::ground in analysis.ground's frame).
    SiteScore judgeSite(const GridAnalysis& analysis, int rank, const Eigen::Vector2d& ground) const;

    // What `analysis` holds under the truth's disc at `place` (GroundTruthMap's horizontal frame).
    DiscAnalysis analyseDisc(const GridAnalysis& analysis, const Eigen::Vector2d& place) const;

    const GroundTruthMap& map() const { return map_; }
    // The centres of the truly clear discs, 0.1 m apart.
    const std::vector<Eigen::Vector2d>& clearDiscs() const { return clear_discs_; }
    const TruthLimits& limits() const { return limits_; }

private:
    const Scene& scene_;
    const GroundTruth& truth_;
    TruthLimits limits_;
    GroundTruthMap map_;
    std::vector<Eigen::Vector2d> clear_discs_;
};

inline constexpr double kPSafeBinEdges[] = {0.0, 0.99, 0.999, 0.9999, 1.0};
int pSafeBin(double p_safe);  // the bin of ScoreTotals::p_safe_sites

// Sums of scene scores: the rows of the evaluation's table.
struct ScoreTotals {
    int scenes = 0;
    int cells = 0, safe_cells = 0, false_safe_cells = 0, hazardous_cells = 0, clear_cells = 0, clear_found = 0;
    int safe_cells_at_edges = 0;
    int sites = 0, false_safe_sites = 0;
    int scenes_with_site = 0;
    int scenes_with_false_safe_site = 0;
    int chosen_clear = 0;                  // scenes whose best site is truly clear
    int scenes_without_site = 0;
    int scenes_with_clear_disc = 0;
    int without_site_but_clear_disc = 0;   // "no site" said wrongly: a clear disc was there
    int with_site_but_no_clear_disc = 0;   // a site given where none could be right
    // p_safe's reliability: sites and truly clear sites with p_safe in [0, 0.99), [0.99, 0.999),
    // [0.999, 0.9999) and [0.9999, 1] (kPSafeBinEdges).
    std::array<int, 4> p_safe_sites{}, p_safe_clear{};

    void add(const SceneScore& score);
    static double share(int part, int whole) { return whole > 0 ? double(part) / whole : 0.0; }
    double falseSafeCellRate() const { return share(false_safe_cells, safe_cells); }
    double clearFoundRate() const { return share(clear_found, clear_cells); }
    double falseSafeSiteRate() const { return share(false_safe_sites, sites); }
    double chosenClearRate() const { return share(chosen_clear, scenes_with_site); }
};

}  // namespace landsite
