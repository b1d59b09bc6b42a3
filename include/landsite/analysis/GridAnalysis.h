#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/GridBinning.h"
#include "landsite/core/Scene.h"

namespace landsite {

enum class Verdict { Safe, Unsafe, Unknown };
const char* toString(Verdict verdict);

// Why a cell is not safe. A cell may have several reasons; a safe cell has none.
enum CellReason : std::uint32_t {
    kTooFewPoints = 1u << 0,     // fewer than min_points: unknown
    kNoPlane = 1u << 1,          // the points are degenerate (a line): unknown
    kTooSteep = 1u << 2,         // slope over max_slope
    kSlopeUncertain = 1u << 3,   // slope + k sigma over max_slope
    kNeighborsDiffer = 1u << 4,  // mean neighbour angle over max_neighbor
    kTooRough = 1u << 5,         // roughness_m over max_residual
    kNoNeighbors = 1u << 6,      // no neighbouring plane to compare with: unknown
};
// Reason names as the report spells them ("too_steep", ...), in bit order.
std::vector<std::string> reasonNames(std::uint32_t reasons);

// Everything the analysis says about one cell. Figures that need a plane are empty without one.
struct CellResult {
    int row = 0, col = 0;
    int points = 0;
    GridBinning::PixelBounds pixels{};
    Verdict verdict = Verdict::Unknown;
    std::uint32_t reasons = 0;

    bool has_plane = false;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, normal . up >= 0
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // metres, camera frame
    double slope_deg = 0;
    double slope_sigma_deg = 0;
    std::optional<double> neighbor_deg;  // mean angle to the neighbouring planes (up to 8)
    std::optional<double> kurtosis;      // excess kurtosis of the residuals (eq. 19)
    double rms_m = 0;                    // RMS point-to-plane distance
    double max_residual_m = 0;           // largest point-to-plane distance
    // largest distance after a 3x3-pixel mean (CellMetrics.h): what kTooRough judges
    double roughness_m = 0;
    Eigen::Vector2d size_m = Eigen::Vector2d::Zero();  // extent on the plane along image x, y
    // The cell's patch of plane, for drawing: corners in the order (x0,y0) (x1,y0) (x1,y1) (x0,y1)
    // of the image directions.
    std::array<Eigen::Vector3d, 4> corners{};
};

// A landing site: a safe cell whose neighbours are all safe, ranked by score.
struct LandingSite {
    int rank = 0;  // 1 is best
    int row = 0, col = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double clearance_m = 0;  // ground distance to the nearest unsafe or unknown cell, or the edge
    double clearance_cells = 0;  // the same in cell units (see clearanceInCells)
    double score = 0;            // siteScore(): clearance discounted for slope and roughness
};

struct GridAnalysis {
    AnalysisOptions options;
    GridBinning binning;
    std::vector<CellResult> cells;  // row-major, rows * cols
    std::vector<LandingSite> sites;

    int rows() const { return options.rows; }
    int cols() const { return options.cols; }
    const CellResult& cell(int r, int c) const {
        return cells[static_cast<std::size_t>(r) * options.cols + c];
    }
    int count(Verdict v) const;
};

// Runs the whole analysis of chapter IV on a scene: binning, plane fits, cell metrics, neighbour
// angles, verdicts and ranked sites. Options are checked first (OptionsError). The cells are
// fitted on options.threads threads (rows of cells handed out in turn); each cell's figures
// depend only on its own points, so the result is the same for any number of threads.
GridAnalysis analyzeScene(const Scene& scene, AnalysisOptions options);

// The same into `analysis`, reusing the storage of what it held: a viewer that analyses every
// frame then allocates nothing once the sizes have settled.
void analyzeScene(const Scene& scene, AnalysisOptions options, GridAnalysis& analysis);

// The neighbour angles and verdicts of chapter IV C for cells whose own figures (points, plane,
// slope, sigma, residuals) are filled in: sets neighbor_deg, verdict and reasons of every cell.
// Row-major, options.rows x options.cols. analyzeScene calls it; tests call it on built cells.
void judgeCells(std::vector<CellResult>& cells, const AnalysisOptions& options);

}  // namespace landsite
