#include "landsite/render/ViewModel.h"

#include <algorithm>
#include <cmath>

namespace landsite {

double ColorScale::position(double value) const {
    if (!(max > min) || !std::isfinite(value)) return 0.0;
    return std::clamp((value - min) / (max - min), 0.0, 1.0);
}

std::optional<ColorScale> colorScale(ColorMode mode, const AnalysisOptions& options) {
    switch (mode) {
        case ColorMode::Slope:
            return ColorScale{"SLOPE", "DEG", 0.0, std::min(2.0 * options.max_slope_deg, 90.0),
                              options.max_slope_deg};
        case ColorMode::Neighbor:
            return ColorScale{"NEIGHBOR", "DEG", 0.0,
                              std::min(2.0 * options.max_neighbor_deg, 180.0),
                              options.max_neighbor_deg};
        case ColorMode::Kurtosis:
            // Excess kurtosis: 0 for Gaussian residuals, -1.2 for uniform ones, large for a few
            // outliers (a post, a cable) standing off an otherwise good plane.
            return ColorScale{"KURTOSIS", "", -2.0, 6.0, std::nullopt};
        case ColorMode::Threshold:
        case ColorMode::TopPicks: return std::nullopt;
    }
    return std::nullopt;
}

Rgba cellColor(ColorMode mode, const CellResult& cell, const AnalysisOptions& options,
               int pick_rank) {
    switch (mode) {
        case ColorMode::Threshold:
            return cell.verdict == Verdict::Safe     ? kSafeColor
                   : cell.verdict == Verdict::Unsafe ? kUnsafeColor
                                                     : kUnknownColor;
        case ColorMode::TopPicks:
            return pick_rank >= 1 && pick_rank <= kTopPickCount ? kPickColors[pick_rank - 1]
                                                                : kDimmedColor;
        case ColorMode::Slope:
        case ColorMode::Neighbor:
        case ColorMode::Kurtosis: break;
    }
    std::optional<double> value;
    if (cell.has_plane) {
        if (mode == ColorMode::Slope) value = cell.slope_deg;
        if (mode == ColorMode::Neighbor) value = cell.neighbor_deg;
        if (mode == ColorMode::Kurtosis) value = cell.kurtosis;
    }
    if (!value || !std::isfinite(*value)) return kUnknownColor;
    return viridis(colorScale(mode, options)->position(*value));
}

std::vector<int> topPickRanks(const GridAnalysis& analysis) {
    std::vector<int> ranks(analysis.cells.size(), 0);
    std::vector<LandingSite> sites = analysis.sites;
    std::stable_sort(sites.begin(), sites.end(),
                     [](const LandingSite& a, const LandingSite& b) { return a.rank < b.rank; });
    int given = 0;
    for (const LandingSite& site : sites) {
        if (given == kTopPickCount) break;
        if (site.row < 0 || site.row >= analysis.rows() || site.col < 0 ||
            site.col >= analysis.cols())
            continue;
        int& rank = ranks[static_cast<std::size_t>(site.row) * analysis.cols() + site.col];
        if (rank == 0) rank = ++given;
    }
    return ranks;
}

namespace {

ColorBar colorBarFor(ColorMode mode, const AnalysisOptions& options) {
    ColorBar bar;
    if (auto scale = colorScale(mode, options)) {
        bar.title = scale->unit.empty() ? scale->title : scale->title + " (" + scale->unit + ")";
        bar.scale = std::move(scale);
        bar.swatches.push_back({"NO DATA", kUnknownColor});
        return bar;
    }
    if (mode == ColorMode::Threshold) {
        bar.title = "VERDICT";
        bar.swatches = {{"SAFE", kSafeColor}, {"UNSAFE", kUnsafeColor}, {"UNKNOWN", kUnknownColor}};
    } else {
        bar.title = "TOP PICKS";
        bar.swatches = {{"1ST", kPickColors[0]},
                        {"2ND", kPickColors[1]},
                        {"3RD", kPickColors[2]},
                        {"OTHER", kDimmedColor}};
    }
    return bar;
}

}  // namespace

ViewModel buildViewModel(const GridAnalysis& analysis, const ViewState& view) {
    ViewModel model;
    model.rows = analysis.rows();
    model.cols = analysis.cols();
    const std::vector<int> ranks = topPickRanks(analysis);
    const std::size_t expected = static_cast<std::size_t>(std::max(model.rows, 0)) *
                                 static_cast<std::size_t>(std::max(model.cols, 0));
    const std::size_t n = std::min(analysis.cells.size(), expected);
    model.cells.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const CellResult& cell = analysis.cells[k];
        CellView v;
        v.index = static_cast<int>(k);
        v.id = {static_cast<int>(k) / model.cols, static_cast<int>(k) % model.cols};
        v.pixels = cell.pixels;
        v.pick_rank = ranks[k];
        v.fill = cellColor(view.color, cell, analysis.options, v.pick_rank);
        v.selected = view.selection.count(v.id) > 0;
        v.has_plane = cell.has_plane;
        model.cells.push_back(v);
    }
    for (const CellView& v : model.cells) {
        if (view.mode == ViewMode::View2D && view.overlay3d && v.selected)
            model.overlay_cells.push_back(v.index);
        if (view.mode == ViewMode::View3D && view.show_planes && v.has_plane)
            model.plane_cells.push_back(v.index);
    }
    model.bar = colorBarFor(view.color, analysis.options);
    return model;
}

}  // namespace landsite
