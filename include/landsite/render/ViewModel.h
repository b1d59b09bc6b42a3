#pragma once
// The pure C++ half of the renderer, in the manner of Polyscope: from an analysis and a view state
// it decides what is shown (which cells, which colours, which points go over the 2D view, what the
// colour bar says) without touching OpenGL, so that all of it is testable without a GPU. The GL
// back end (Renderer) only uploads and draws what this gives.
#include <optional>
#include <string>
#include <vector>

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
// (`pick_rank` 1..3 for the best three sites, 0 otherwise).
Rgba cellColor(ColorMode mode, const CellResult& cell, const AnalysisOptions& options,
               int pick_rank);

struct CellView {
    int index = 0;  // row-major, as GridAnalysis::cells
    CellId id{0, 0};
    GridBinning::PixelBounds pixels{};
    Rgba fill;              // the colour mode's colour (what cellColor gives)
    bool selected = false;  // drawn blue instead
    bool has_plane = false;
    int pick_rank = 0;  // 1..3 when among the top picks (every mode knows it)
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
};

// Ranks of the best kTopPickCount sites by cell index (0 for the rest), from GridAnalysis::sites.
std::vector<int> topPickRanks(const GridAnalysis& analysis);

ViewModel buildViewModel(const GridAnalysis& analysis, const ViewState& view);

}  // namespace landsite
