#pragma once
// The thesis's "top picks" (TopPickCount, never written): places on the ground where the vehicle
// can land, ranked for the supervisor.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/CellResult.h"
#include "landsite/analysis/GroundFrame.h"
#include "landsite/analysis/GroundMap.h"

namespace landsite {

// A landing site: a place on the ground (GroundMap.h) where a disc of the vehicle's radius holds
// only safe cells and no obstruction stands within the margin; ranked by siteScore().
struct LandingSite {
    int rank = 0;  // 1 is best
    int row = 0, col = 0;  // the cell under the centre; -1 where no cell of the frame covers it
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the centre on that cell's plane, camera frame
    Eigen::Vector2d ground = Eigen::Vector2d::Zero();    // the centre in the ground frame (u, v), metres
    double clearance_m = 0;  // ground distance to the nearest unsafe, unknown or unseen ground
    double obstacle_distance_m = 0;  // to the nearest obstruction (infinity: none in view)
    double distance_m = 0;   // from the point below the camera (the ground frame's origin)
    double slope_deg = 0;    // the worst over the cells under the vehicle's disc
    double roughness_m = 0;  // the same
    double score = 0;        // siteScore()
    // From the elevation map (FootprintMap.h); a site of the cells' raster (the thesis's criteria,
    // a descent's memory) has p_safe 1 and the other figures 0.
    double p_safe = 1;            // the probability, under the noise model, that the disc is safe
    double slope_sigma_deg = 0;   // of slope_deg, the footprint plane's tilt
    double deviation_m = 0;       // the largest |mean height less the plane| of a cell under the disc
    double deviation_sigma_m = 0; // that cell's sigma
    double unknown_share = 0;     // of the disc of radius + margin, ground with no point
    // Why it was chosen, for the supervisor: "clear_disc", "obstacle_free_margin", "level",
    // "smooth", "below_vehicle" (within the vehicle's radius of the point below the camera).
    std::vector<std::string> reasons;

    // The clear disc about the centre (at least the vehicle's radius): its clearance.
    double radius_m() const { return clearance_m; }
};

// The ranking score of a site (docs/analysis.md):
//   min(clearance, 3 R) / ((1 + slope/max_slope) (1 + roughness/max_residual) (1 + distance/(4 R)))
// with R the vehicle's radius (under the thesis's criteria, which have no vehicle, `resolution_m`):
// room up to three radii counts, and each of slope, roughness at their limits and a distance of
// four radii from the point below the camera halves it.
double siteScore(double clearance_m, double slope_deg, double roughness_m, double distance_m,
                 double resolution_m, const AnalysisOptions& options);

// Sites on a ground map with its clearances: pixels whose clearance is at least the vehicle's
// radius and whose obstacle distance at least radius + margin (under the thesis's criteria: every
// Safe pixel). Ranked by score; a candidate within 2 radii of a better site is dropped so that the
// picks are distinct places; at most options.max_sites are kept. Fills everything but centroid
// (row, col from the map's cell; slope and roughness the worst over the disc of the vehicle's radius).
std::vector<LandingSite> findLandingSites(const GroundMap& map, const AnalysisOptions& options);
// The same into `sites` (cleared first), reusing its storage.
void findLandingSites(const GroundMap& map, const AnalysisOptions& options, std::vector<LandingSite>& sites);

// Sites on the elevation map's footprints: positions whose clearance (to any MapReason) is at
// least the vehicle's radius, whose nearest obstruction is at least radius + margin away and whose
// p_safe reaches options.confidence; ranked by siteScore() with the footprint's slope and
// roughness, distinct places 2 radii apart, at most options.max_sites. Fills everything but
// row, col (-1) and centroid (on the footprint's plane in `frame`).
struct ElevationMap;
struct FootprintMap;
void findMapSites(const ElevationMap& map, const FootprintMap& footprints, const GroundFrame& frame,
                  const AnalysisOptions& options, std::vector<LandingSite>& sites);

// Whether a disc of `radius` about ground `centre` (its centre point `centre_point`, camera frame)
// has its rim, at the height of its centre, inside the map's image with a pixel to spare: the
// view's edge exactly, where the map's cells only know it to a cell (a disc 4.5 m out in a tilted
// view reached 0.4 pixel past it). True without a camera.
bool discInView(const ElevationMap& map, const GroundFrame& frame, const Eigen::Vector3d& centre_point,
                const Eigen::Vector2d& centre, double radius);

// Each site's centroid: the point of its cell's plane on the vertical through its ground centre
// (the ground plane there when the cell has no plane). `cells` is row-major with `cols` columns.
void placeSites(std::span<LandingSite> sites, std::span<const CellResult> cells, int cols, const GroundFrame& frame);

// The vehicle's disc at a site, for drawing: `segments` points on the circle of `radius_m` about
// the site's ground centre, lifted to the height of its centroid (camera frame).
std::vector<Eigen::Vector3d> siteRing(const LandingSite& site, double radius_m, const GroundFrame& frame,
                                      int segments = 48);

}  // namespace landsite
