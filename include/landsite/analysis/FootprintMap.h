#pragma once
// The vehicle's footprint tried at every position of the elevation map (ElevationMap.h), as
// planetary hazard detection does (ALHAT; NASA's Simple Safe Site Selection): the plane through the
// footprint and its covariance from summed-area tables of the cells' moments (O(1) a position), each
// cell's deviation from it judged with that cell's own noise, obstructions within radius + margin,
// ground that cannot be reached from the ground found, and the probability that a disc is safe.
// docs/analysis.md states every test and its false alarm rate.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/ElevationMap.h"

namespace landsite {

// False alarm rate of the thin-obstacle test on one cell: the chance that the second highest of a
// column's points on ground within the limit rises past it by noise alone.
inline constexpr double kColumnFalseAlarm = 1e-5;
// A cell is uneven when its deviation passes max_step / 2 by this many of its sigmas.
inline constexpr double kUnevenSigmas = 3.0;
// Within a site's margin a cell rising to max_obstacle less this many of its sigmas is an obstruction.
inline constexpr double kMarginSigmas = 1.0;
// A site's disc needs ground whose points' depth noise is at most this many times max_step.
inline constexpr double kFlatPointSigma = 1.25;

// Why a map cell blocks a landing site there (bits; a cell may have several).
enum MapReason : std::uint8_t {
    kMapUnknown = 1u << 0,      // no point and not a one-cell gap, or cut by the view's edge
    kMapNoPlane = 1u << 1,      // too little known ground about it for the footprint's plane
    kMapObstruction = 1u << 2,  // stands above the plane by more than max_obstacle (its mean, by
                                // more than noise could raise it, or a thin thing or an overhang by
                                // its second highest point); on unknown ground: touches an
                                // obstruction through unknown ground, may hide it
    kMapUneven = 1u << 3,       // deviates from the plane by more than max_step / 2 (an edge, a bump)
    kMapOffGround = 1u << 4,    // not reached from the ground without a step over max_step
    kMapSteep = 1u << 5,        // the plane of the footprint about it is steeper than max_slope
};
// The names the report and the viewer use ("unknown", "no_plane", "obstruction", "uneven",
// "off_ground", "steep"), in bit order.
std::vector<std::string> mapReasonNames(std::uint8_t reasons);

struct FootprintMap {
    int width = 0, height = 0;  // the elevation map's
    double resolution_m = 0;
    int window = 0;             // the plane's square: (2 window + 1) cells a side, the disc's bounding box
    // How much larger the cells' deviations are than the noise model says (>= 1; every
    // deviation_sigma_m includes it): the scene's own check of --disparity-noise.
    double noise_scale = 1.0;
    // Per map cell, row-major as the elevation map. The plane is fitted to the known cells of the
    // square about the cell (at least half of it known), each cell's mean counting once.
    std::vector<std::uint8_t> has_plane;
    std::vector<float> plane_height_m;   // the plane at the cell's centre
    std::vector<float> plane_sigma_m;    // its standard error there
    std::vector<float> slope_deg, slope_sigma_deg;
    std::vector<float> roughness_m;      // RMS of the square's cells about the plane
    std::vector<float> gradient_u, gradient_v;  // the plane's dh/du and dh/dv
    // How high the cell's surface may rise above the plane: its mean's deviation plus the part
    // of its spread beyond the noise, or its second highest point less that point's noise quantile.
    std::vector<float> rise_m;
    std::vector<float> deviation_m;      // the cell's mean less the plane of its own square
    std::vector<float> deviation_sigma_m;
    std::vector<std::uint8_t> reasons;   // MapReason bits; 0: the cell may lie under a site
    // P(slope <= max_slope) times, over the cells of the disc of the vehicle's radius, the product
    // of P(|deviation| <= max_obstacle): the chance, under the noise model, that a vehicle set down
    // here meets neither a slope nor an obstacle beyond its limits. 0 without a plane.
    std::vector<float> p_safe;
    std::vector<float> clearance_m;          // to the nearest cell with any reason (the map's edge counts)
    std::vector<float> obstacle_distance_m;  // to the nearest obstruction, infinity for none

    std::size_t size() const { return static_cast<std::size_t>(width) * height; }
};

// Every layer above for `map` and the vehicle of `options`.
FootprintMap evaluateFootprints(const ElevationMap& map, const AnalysisOptions& options);
void evaluateFootprints(const ElevationMap& map, const AnalysisOptions& options, FootprintMap& out);

// How far, in cells, the obstacle in obstruction cell (x, y) may reach unseen into the cells beside
// it: a sliver covering a share s of a cell raises its mean by s times the obstacle's height (at
// least max_obstacle, and at least the cell's own rise), which joinObstructions' test
// (kUnevenSigmas of the cell's sigma) misses while it stays under that test and one sigma of
// noise. The noisiest neighbour that is not an obstruction tells; a whole cell at most, or where a
// neighbour's noise is not known.
double obstructionSpillCells(const FootprintMap& footprints, int x, int y, double max_obstacle_m);

// A candidate site checked against its own footprint's plane rather than each cell's: every cell
// of the disc known, seen whole and even (|deviation| beyond max_step / 2 by kUnevenSigmas), none
// within radius + margin rising over max_obstacle above the site's plane (a pallet's top, which
// its own plane calls level), no obstruction whose spill (obstructionSpillCells) past its near
// side reaches into radius + margin, and p_safe recomputed on the site's plane.
struct SiteCheck {
    bool ok = false;
    double p_safe = 0;
    double deviation_m = 0, deviation_sigma_m = 0;  // the disc's largest |deviation| and its sigma
    double unknown_share = 0;                        // of the disc with the margin
    std::uint8_t reasons = 0;                        // MapReason bits of what failed
};
// A map cell a site's check found wanting, and why (MapReason bits).
struct FlaggedCell {
    std::size_t cell = 0;  // ElevationMap::index
    std::uint8_t reasons = 0;
};
// `flagged`, when given, receives every cell that fails and the check goes on past the first
// (what the viewer draws to say why no site); without it the check stops at the first.
SiteCheck checkSite(const ElevationMap& map, const FootprintMap& footprints, int x, int y,
                    const AnalysisOptions& options, std::vector<FlaggedCell>* flagged = nullptr);

// The z for which the second highest of n standard normal samples exceeds it with probability at
// most `alpha` (the highest, for n = 1): a bound, C(n, 2) (1 - Phi(z))^2 = alpha.
double secondHighestQuantile(std::uint32_t n, double alpha);

}  // namespace landsite
