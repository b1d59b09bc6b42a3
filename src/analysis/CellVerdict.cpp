#include "landsite/analysis/CellVerdict.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "landsite/analysis/PlaneFit.h"

namespace landsite {
namespace {

constexpr std::uint32_t kUnknownReasons = kTooFewPoints | kNoPlane | kNoNeighbors;

}  // namespace

const char* toString(Verdict verdict) {
    switch (verdict) {
        case Verdict::Safe: return "safe";
        case Verdict::Unsafe: return "unsafe";
        case Verdict::Unknown: return "unknown";
    }
    return "unknown";
}

std::vector<std::string> reasonNames(std::uint32_t reasons) {
    static constexpr const char* kNames[] = {"too_few_points", "no_plane",    "too_steep", "slope_uncertain",
                                             "neighbors_differ", "too_rough", "no_neighbors", "step",
                                             "kurtosis", "map_hazard"};
    std::vector<std::string> names;
    for (std::uint32_t bit = 0; bit < std::size(kNames); ++bit)
        if (reasons & (1u << bit)) names.emplace_back(kNames[bit]);
    return names;
}

void measureNeighbourAngles(std::vector<CellResult>& cells, int rows, int cols) {
    auto at = [&](int r, int c) -> CellResult& { return cells[static_cast<std::size_t>(r) * cols + c]; };
    // The thesis's ProximityEvaluation: the mean angle to the (up to 8) neighbours with planes.
    // Each angle is computed once, for the four neighbours ahead in row-major order (right, and
    // the three below), and read back for the four behind. Two rows of these are kept: a row's
    // means are complete once the row below it is done. NaN marks a pair without two planes.
    constexpr int kAhead[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    // The eight neighbours in the thesis's order, and which cell's slot holds each angle.
    struct Neighbour {
        int dr, dc, slot;
        bool own;  // in this cell's slots, else in the neighbour's
    };
    constexpr Neighbour kNeighbours[8] = {{-1, -1, 3, false}, {-1, 0, 2, false}, {-1, 1, 1, false},
                                          {0, -1, 0, false},  {0, 1, 0, true},   {1, -1, 1, true},
                                          {1, 0, 2, true},    {1, 1, 3, true}};
    constexpr double kNoAngle = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> ahead(2 * static_cast<std::size_t>(cols) * 4, kNoAngle);
    auto slot = [&](int r, int c, int k) -> double& {
        return ahead[(static_cast<std::size_t>(r & 1) * cols + c) * 4 + k];
    };
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const CellResult& cell = at(r, c);
            for (int k = 0; k < 4; ++k) {
                const int nr = r + kAhead[k][0], nc = c + kAhead[k][1];
                const bool both = cell.has_plane && nr < rows && nc >= 0 && nc < cols && at(nr, nc).has_plane;
                slot(r, c, k) = both ? planeAngleDegrees(cell.normal, at(nr, nc).normal) : kNoAngle;
            }
        }
        // Row r - 1's slots are still those of row r - 1.
        for (int c = 0; c < cols; ++c) {
            CellResult& cell = at(r, c);
            cell.neighbor_deg.reset();
            if (!cell.has_plane) continue;
            double sum = 0;
            int count = 0;
            for (const Neighbour& nb : kNeighbours) {
                const int nr = r + nb.dr, nc = c + nb.dc;
                if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
                const double angle = nb.own ? slot(r, c, nb.slot) : slot(nr, nc, nb.slot);
                if (std::isnan(angle)) continue;
                sum += angle;
                ++count;
            }
            if (count > 0) cell.neighbor_deg = sum / count;
        }
    }
}

void judgeCell(CellResult& cell, const AnalysisOptions& options) {
    const bool thesis = options.criteria == Criteria::Thesis;
    const double confidence = thesis ? 0.0 : options.slope_confidence;
    const bool kurtosis_test = !thesis && !std::isnan(options.max_kurtosis);
    std::uint32_t reasons = 0;
    // min_points >= 4, so a cell too small to fit is always "too few points", never "no plane".
    if (cell.points < options.min_points) reasons |= kTooFewPoints;
    if (!cell.has_plane && cell.points >= 4) reasons |= kNoPlane;
    if (cell.has_plane && !cell.neighbor_deg) reasons |= kNoNeighbors;
    if (reasons & kUnknownReasons) {
        cell.verdict = Verdict::Unknown;
        cell.reasons = reasons;
        return;
    }
    if (cell.slope_deg > options.max_slope_deg)
        reasons |= kTooSteep;
    else if (cell.slope_deg + confidence * cell.slope_sigma_deg > options.max_slope_deg)
        reasons |= kSlopeUncertain;
    if (*cell.neighbor_deg > options.max_neighbor_deg) reasons |= kNeighborsDiffer;
    if (!thesis) {
        if (cell.roughness_m > options.max_residual_m) reasons |= kTooRough;
        if (cell.step_m > options.max_step_m) reasons |= kStep;
        if (kurtosis_test && cell.kurtosis && *cell.kurtosis > options.max_kurtosis) reasons |= kKurtosis;
    }
    cell.reasons = reasons;
    cell.verdict = reasons ? Verdict::Unsafe : Verdict::Safe;
}

void judgeCells(std::vector<CellResult>& cells, const AnalysisOptions& options) {
    measureNeighbourAngles(cells, options.rows, options.cols);
    for (CellResult& cell : cells) judgeCell(cell, options);
}

}  // namespace landsite
