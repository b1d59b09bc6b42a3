#pragma once
// The pure C++ half of the renderer, in the manner of Polyscope: from an analysis and a view state
// it decides what is shown (which cells, which colours, which points go over the 2D view, what the
// colour bar says) without touching OpenGL, so that all of it is testable without a GPU. The GL
// back end (Renderer) only uploads and draws what this gives.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/render/ColorMap.h"
#include "landsite/render/ViewState.h"

namespace landsite {

// How a continuous figure maps to the colour map: value min -> viridis(0), max -> viridis(1).
struct ColorScale {
    std::string title;  // "SLOPE"
    std::string unit;   // "DEG"
    double min = 0, max = 1;
    std::optional<double> threshold;  // the limit the analysis applies, drawn as a tick
    double position(double value) const;  // (value - min) / (max - min), clamped to [0, 1]
};
// The scale of the Slope, Neighbor and Kurtosis modes; nullopt for Threshold and TopPicks.
// Slope and neighbour angles span 0 .. 2 x their limit (the limit sits mid-bar, where decisions
// are made; steeper clamps to the top); excess kurtosis spans -2 .. 6 (0: Gaussian residuals).
std::optional<ColorScale> colorScale(ColorMode mode, const AnalysisOptions& options);

// The colour of one cell in a mode, before selection: the figure through viridis, grey when the
// cell lacks the figure; verdict colours for Threshold; medal colours or dimmed for TopPicks
// (`pick_rank` 1..3 for a cell under one of the best three sites' discs, 0 otherwise).
Rgba cellColor(ColorMode mode, const CellResult& cell, const AnalysisOptions& options,
               int pick_rank);

struct CellView {
    int index = 0;  // row-major, as GridAnalysis::cells
    CellId id{0, 0};
    GridBinning::PixelBounds pixels{};
    Rgba fill;              // the colour mode's colour (what cellColor gives)
    bool selected = false;  // drawn in kSelectedColor instead
    bool has_plane = false;
    int pick_rank = 0;  // 1..3 when under a top pick's disc (every mode knows it)
};

// One of the top picks as what it is: the vehicle's disc on the ground at a landing site, drawn as
// a ring in the pick's medal colour in both views.
struct PickRing {
    int rank = 0;  // 1..kTopPickCount, the medal (the order among the picks, not LandingSite::rank)
    Rgba color;    // kPickColors[rank - 1]
    int site = 0;  // index into GridAnalysis::sites
    double radius_m = 0;  // the vehicle's (AnalysisOptions::vehicle_radius_m)
    // The 3D view: the disc's edge in the camera frame, a closed loop (the last point joins the
    // first), lifted lift_m along the ground's up (toward the camera) so that neither the cloud
    // nor the planes under it hide it; see ringLiftM.
    std::vector<Eigen::Vector3d> points;
    double lift_m = 0;
    // The 2D view: the edge on the ground (not lifted) through the camera model, in the image's
    // pixel coordinates (x, y) = (column j, row i) of PinholeModel::project, so pixel (i, j)'s
    // centre is (j, i); an ellipse where the ground is tilted. A closed loop like `points`; empty
    // when the camera model is invalid or part of the disc is behind the camera.
    std::vector<Eigen::Vector2d> pixels;
};

// One elevation-map cell drawn as a square on the ground: a cell that stops the nearest miss
// (TopPicks, no site; NearestMiss.h) in its reason's colour (missReasonColor), or a cell of a map
// layer (F6..F8) in the layer's colour.
struct GroundMark {
    Rgba color;
    // The cell's square on the ground at its height, camera frame, lifted as the rings are.
    std::array<Eigen::Vector3d, 4> corners{};
    // The same square at the cell's height through the camera model, image pixel coordinates as
    // PickRing::pixels; false when the camera model is invalid or a corner is behind the camera.
    std::array<Eigen::Vector2d, 4> pixels{};
    bool has_pixels = false;
};

// The legend: a gradient with labelled ends and a threshold tick for continuous modes, swatches
// for the discrete ones.
struct ColorBar {
    std::string title;                // "SLOPE (DEG)", "THRESHOLD", ...
    std::optional<ColorScale> scale;  // continuous modes
    struct Swatch {
        std::string label;
        Rgba color;
    };
    std::vector<Swatch> swatches;  // discrete modes
};

struct ViewModel {
    int rows = 0, cols = 0;
    std::vector<CellView> cells;  // every cell, row-major
    ColorBar bar;
    // Cells whose points and plane are drawn over the 2D view (overlay3d on, 2D, selected).
    std::vector<int> overlay_cells;
    // Planes drawn in 3D (show_planes on and the cell has a plane).
    std::vector<int> plane_cells;
    // TopPicks mode with a valid ground frame: the best sites' discs, best first. With no site,
    // the nearest miss's disc (rank 0, kMissColor), and the margin's circle when an obstruction
    // there is what stops it.
    std::vector<PickRing> rings;
    // TopPicks, no site: what stops the nearest miss; a map layer mode: the map's cells.
    std::vector<GroundMark> marks;
};

// The best kTopPickCount sites of GridAnalysis::sites by rank, as indices into it, best first:
// sites whose cell is outside the grid, or is that of a better pick, are passed over.
std::vector<int> topPicks(const GridAnalysis& analysis);

// Ranks 1..kTopPickCount by cell index (0 for the rest): the cells with safe ground under each
// pick's disc of the vehicle's radius on the ground map, a better pick winning a cell two discs
// share; without a map (or a disc too small to hold a map pixel) the pick's own cell.
std::vector<int> topPickRanks(const GridAnalysis& analysis);

// Row-major indices, ascending, of the cells that hold Safe ground-map pixels whose centres lie
// within radius_m of `centre` (ground frame, metres). Empty without a map.
std::vector<int> cellsUnderDisc(const GroundMap& map, const Eigen::Vector2d& centre, double radius_m);

// How far the 3D view draws a cell's plane toward the eye: 3 RMS residuals, at most 10 cm, so that
// the plane covers the noise of the points it was fitted to (0 without a finite RMS).
double planeLiftM(const CellResult& cell);

// How far a pick's ring is lifted over the height of its centre: a centimetre over the highest the
// ground under the disc can stand there, which is the larger of the site's roughness and the
// lift of the planes drawn under it (the cells `under`), plus the rise of a slope of the site's
// worst slope across the radius (at most one radius).
double ringLiftM(const LandingSite& site, double radius_m, std::span<const CellResult> cells,
                 std::span<const int> under);

// The rings of the top picks (nothing without a valid ground frame); `segments` points a ring.
std::vector<PickRing> pickRings(const GridAnalysis& analysis, int segments = 48);

// The nearest miss's circles (rank 0): the vehicle's disc, and radius + margin when the margin is
// the test it fails. Empty without a miss or a valid ground frame.
std::vector<PickRing> missRings(const GridAnalysis& analysis, int segments = 48);

// The blocking cells of the nearest miss as squares of a map cell each.
std::vector<GroundMark> blockingMarks(const GridAnalysis& analysis);

// The scale of a map layer from the analysis: Elevation in centimetres over the middle 96 % of
// the known heights (at least two --max-obstacle of range); PSafe in nines, -log10(1 - p_safe),
// 0 to 4, the limit at --confidence's; nullopt for Unseen (swatches) and the cells' modes.
std::optional<ColorScale> mapLayerScale(const GridAnalysis& analysis, ColorMode mode);

// A map layer as squares, one per map cell that has the layer's figure (Elevation: a height;
// PSafe: a footprint plane), through `scale`; Unseen: the cells with no point or outside the view
// (kUnseenColor) and the filled one-cell gaps (kFilledColor). At the cell's height, else its
// footprint plane's, else the ground plane's. Empty without a map.
std::vector<GroundMark> mapLayerMarks(const GridAnalysis& analysis, ColorMode mode, const ColorScale* scale);

ViewModel buildViewModel(const GridAnalysis& analysis, const ViewState& view);

// Whether two view states give the same view model of one analysis: they agree on everything
// buildViewModel reads (the mode, the colour mode, the overlay and planes switches, the
// selection), whatever the camera, zoom or point size. The renderer rebuilds its model only when not.
bool sameViewModel(const ViewState& a, const ViewState& b);

}  // namespace landsite
