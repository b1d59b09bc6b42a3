#pragma once
// The words the viewer shows for a cell: the thesis put "Slope: ..., max adjacent: ..., kurtosis:
// ..." in the title bar; we add roughness (what the verdict judges, CellResult::roughness_m), the
// point count and the verdict with its reasons.
#include <string>

#include "landsite/render/ViewState.h"

namespace landsite {
struct CellResult;
struct GridAnalysis;
struct LandingSite;
}  // namespace landsite

namespace landsite::app {

// One line for a cell, e.g.
//   "cell (12, 7): slope 3.2°, neighbour 4.1°, kurtosis 0.35, roughness 12.3 mm, 812 points, safe"
// Figures the cell has no value for read "n/a"; an unsafe cell lists why ("unsafe: too_steep").
std::string describeCell(const CellResult& cell);

// The cells of the panel's landing-site table for a site, e.g. "(+0.01, -0.16) m" (its centre on
// the ground, from the point below the camera), "0.34 m" (the clear disc's radius), "0.16 m"
// (how far from the point below the camera), "0.158" (the score).
struct SiteColumns {
    std::string ground, clear_radius, distance, score;
};
SiteColumns siteColumns(const LandingSite& site);

// One line for a site, the table row's tooltip, e.g.
//   "site 1: ground (+0.01, -0.16) m, clear radius 0.34 m, 0.16 m away, slope 6.3°,
//    roughness 25.0 mm, score 0.158 (clear_disc, level)"
// An obstruction in view adds "obstruction 0.80 m away" after the clear radius.
std::string describeSite(const LandingSite& site);

// The window title: "landsite — <scene name>" and, when a cell was clicked, " — " and its line.
// `analysis` may be null (nothing loaded or analysed yet).
std::string windowTitle(const std::string& scene_name, const ViewState& view,
                        const GridAnalysis* analysis);

}  // namespace landsite::app
