#pragma once
// The words the viewer shows for a cell: the thesis put "Slope: ..., max adjacent: ..., kurtosis:
// ..." in the title bar; we add roughness (what the verdict judges, CellResult::roughness_m), the
// point count and the verdict with its reasons.
#include <string>

#include "landsite/render/ViewState.h"

namespace landsite {
struct CellResult;
struct GridAnalysis;
}  // namespace landsite

namespace landsite::app {

// One line for a cell, e.g.
//   "cell (12, 7): slope 3.2°, neighbour 4.1°, kurtosis 0.35, roughness 12.3 mm, 812 points, safe"
// Figures the cell has no value for read "n/a"; an unsafe cell lists why ("unsafe: too_steep").
std::string describeCell(const CellResult& cell);

// The window title: "landsite — <scene name>" and, when a cell was clicked, " — " and its line.
// `analysis` may be null (nothing loaded or analysed yet).
std::string windowTitle(const std::string& scene_name, const ViewState& view,
                        const GridAnalysis* analysis);

}  // namespace landsite::app
