#pragma once
// The verdicts of chapter IV C on cells whose own figures (points, plane, slope and its sigma,
// roughness, steps, kurtosis) are measured: the thesis's ProximityEvaluation (the mean angle to
// the neighbouring planes), then each cell's tests against the limits of AnalysisOptions.
#include <vector>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/CellResult.h"

namespace landsite {

// Sets every cell's neighbor_deg: the mean angle between its plane and those of its (up to 8)
// neighbours with planes (each at most 90 degrees: an angle between planes); empty without a
// plane or such a neighbour. Row-major, rows x cols.
void measureNeighbourAngles(std::vector<CellResult>& cells, int rows, int cols);

// Sets verdict and reasons of one cell from its figures and neighbor_deg: unknown with too few
// points, no plane or no neighbour; else unsafe for each limit it passes (under the thesis's
// criteria only slope and neighbour angle count), safe for none.
void judgeCell(CellResult& cell, const AnalysisOptions& options);

// Both, for every cell of an options.rows x options.cols grid. analyzeScene calls it after
// measuring steps (measureSteps), so that the step test sees them.
void judgeCells(std::vector<CellResult>& cells, const AnalysisOptions& options);

}  // namespace landsite
