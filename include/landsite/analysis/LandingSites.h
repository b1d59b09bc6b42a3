#pragma once
// The thesis's "top picks" (TopPickCount, never written): safe places ranked for the supervisor.
#include <cstdint>
#include <span>
#include <vector>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite {

// For every cell of a rows x cols grid (row-major), the distance in cell units from its centre to
// the nearest blocked cell, cells beyond the grid counting as blocked. Measured centre to centre
// by an exact Euclidean distance transform (Felzenszwalb and Huttenlocher), less half a cell: the
// radius of the clear disc up to the near side of the blocked cell. That is exact along rows and
// columns and at most 0.21 cell generous on a diagonal. A blocked cell gets 0.
std::vector<double> clearanceInCells(std::span<const std::uint8_t> blocked, int rows, int cols);

// The ranking score of a site: clearance_m / ((1 + slope/max_slope) (1 + roughness/max_residual)),
// metres of clearance discounted by up to 4x for a slope and roughness at their limits.
double siteScore(double clearance_m, double slope_deg, double max_residual_m, const AnalysisOptions& options);

// Sites from judged cells (row-major, options.rows x options.cols): a safe cell whose 8 neighbours
// all exist and are safe. Ranked by score; a candidate within 2 cells (Chebyshev) of a better site
// is dropped so that the picks are distinct places; at most options.max_sites are kept.
std::vector<LandingSite> findLandingSites(std::span<const CellResult> cells, const AnalysisOptions& options);
// The same into `sites` (cleared first), reusing its storage.
void findLandingSites(std::span<const CellResult> cells, const AnalysisOptions& options,
                      std::vector<LandingSite>& sites);

}  // namespace landsite
