#pragma once
// Why there is no landing site: the position of the footprint map (FootprintMap.h) that came
// nearest to being one, the first of findMapSites' tests it fails, and the map cells that stop it,
// so that the summary can say it and the viewer can draw it ("too rough here, unseen there, an
// obstruction within the margin").
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/ElevationMap.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/analysis/GroundFrame.h"

namespace landsite {

// findMapSites' tests in the order it applies them.
enum class SiteTest {
    Room,        // clear ground (no MapReason) out to the vehicle's radius
    Margin,      // no obstruction within radius + margin
    Confidence,  // p_safe at least options.confidence
    OwnPlane,    // checkSite: the disc judged on its own plane (even, seen, noise, the margin's tops)
    View,        // the disc's rim inside the image
};
// "room", "margin", "confidence", "own_plane", "view".
const char* toString(SiteTest test);

// A map cell that keeps the vehicle off the nearest miss.
struct BlockingCell {
    int x = 0, y = 0;                                  // on the elevation map
    Eigen::Vector2d ground = Eigen::Vector2d::Zero();  // its centre, ground frame
    double height_m = 0;  // where to draw it: its mean height, or the footprint's plane where unknown
    std::uint8_t reasons = 0;  // MapReason bits
};

struct NearestMiss {
    SiteTest failed = SiteTest::Room;
    int x = 0, y = 0;                                  // the position on the map
    Eigen::Vector2d ground = Eigen::Vector2d::Zero();  // its centre, ground frame
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // on the footprint's plane, camera frame
    double clearance_m = 0, obstacle_distance_m = 0;
    double p_safe = 0, slope_deg = 0, slope_sigma_deg = 0;
    std::uint8_t own_plane_reasons = 0;  // what checkSite found, when it was run
    // What stops it: under the disc, every cell with a reason; out to radius + margin, the
    // obstructions; when the disc's own plane fails, the cells checkSite flags.
    std::vector<BlockingCell> blocking;
};

// The position that passes the most of the tests in SiteTest's order, the best by the measure of
// the first test it fails (the most room; the farthest obstruction; the highest p_safe, for the
// last three), the nearer to the point below the camera on a tie. For a map findMapSites found no
// site on; nullopt without a footprint map, or when a position passes every test after all.
std::optional<NearestMiss> findNearestMiss(const ElevationMap& map, const FootprintMap& footprints,
                                           const GroundFrame& frame, const AnalysisOptions& options);

}  // namespace landsite
