#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/CellResult.h"
#include "landsite/analysis/ElevationMap.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/analysis/GridBinning.h"
#include "landsite/analysis/GroundFrame.h"
#include "landsite/analysis/GroundMap.h"
#include "landsite/analysis/LandingSites.h"
#include "landsite/analysis/NearestMiss.h"
#include "landsite/analysis/PinholeModel.h"
#include "landsite/core/Scene.h"

namespace landsite {

struct GridAnalysis {
    AnalysisOptions options;        // as given, checked; options.up is what slopes were judged against
    GridBinning binning;
    std::vector<CellResult> cells;  // row-major, rows * cols
    GroundFrame ground;             // the ground the sites stand on, its vertical options.up
    // The ground plane found with no vertical given (RANSAC over the cells): the same as `ground`
    // under --up auto; otherwise how far the given vertical is from the scene's own.
    GroundFrame estimated_ground;
    PinholeModel camera;            // estimated from the points: how the ground maps to pixels
    GroundMap map;                  // the cells' verdicts on the ground, with clearances in metres
    // The landing decision (landsite's criteria): the points on a map of the ground at a tenth of
    // the vehicle's radius, and the vehicle's footprint tried at every position of it.
    ElevationMap elevation;
    FootprintMap footprints;
    // Share of the points on ground the map reaches from the ground plane found (the plane's support).
    double ground_support = 0;
    // What the operator should know about the vertical and the noise model, one sentence each.
    std::vector<std::string> warnings;
    std::vector<LandingSite> sites;
    // No site on the elevation map: the place nearest to being one and what stops it.
    std::optional<NearestMiss> nearest_miss;

    int rows() const { return options.rows; }
    int cols() const { return options.cols; }
    const CellResult& cell(int r, int c) const {
        return cells[static_cast<std::size_t>(r) * options.cols + c];
    }
    int count(Verdict v) const;
};

// Runs the whole analysis of chapter IV on a scene, and what this project adds: binning, plane
// fits, cell metrics, the ground frame (with --up auto a second pass judged against it), steps
// between neighbours, neighbour angles, verdicts, the ground map and ranked sites. Options are checked first (OptionsError). The cells are
// fitted on options.threads threads (rows of cells handed out in turn); each cell's figures
// depend only on its own points, so the result is the same for any number of threads.
GridAnalysis analyzeScene(const Scene& scene, AnalysisOptions options);

// About how much memory analyzeScene needs for `scene` under `options`, bytes: what a command
// weighs before the work (core/MemoryBudget.h). Measured, not derived: a cell costs about 310
// bytes (its CellResult, binning and map share), a point about 100 (the scene's copy, the elevation
// map's, the fit's scratch); docs/analysis.md gives the figures.
std::size_t analysisMemoryBytes(const Scene& scene, const AnalysisOptions& options);

// The same into `analysis`, reusing the storage of what it held: a viewer that analyses every
// frame then allocates nothing once the sizes have settled.
void analyzeScene(const Scene& scene, AnalysisOptions options, GridAnalysis& analysis);

// Marks a safe cell unsafe (kMapHazard) where some of its points lie in an elevation-map column that
// is an obstruction or uneven or rises over `max_obstacle_m` (FootprintMap::rise_m, certain or not),
// or next to one (of 8): an edge or a bump that the cell's one plane averages over.
void markMapHazards(const Scene& scene, const GridBinning& binning, const GroundFrame& frame, const ElevationMap& map,
                    const FootprintMap& footprints, double max_obstacle_m, std::vector<CellResult>& cells);

// Where each site's centre is seen: row and col of the grid cell of its pixel under `camera`,
// -1 where it falls outside the image (or there is no camera).
void locateSites(std::span<LandingSite> sites, const PinholeModel& camera, const GridBinning& binning);

// step_m, obstacle_height_m and obstruction of every cell, heights along `up` (unit, pointing from
// the ground at the camera). Row-major, options.rows x options.cols.
void measureSteps(std::vector<CellResult>& cells, const AnalysisOptions& options, const Eigen::Vector3d& up);

}  // namespace landsite
