#pragma once
// The panel's Analysis section: the grid, the plane fit and the limits a safe cell must meet,
// pushed to the session when one moves, and the verdict counts of the last analysis.
#include "ViewerPanel.h"

namespace landsite::app {

void drawAnalysisSection(ViewerSession& session, PanelState& panel);

// The plane fit combo's rows, in order: disparity (noise-weighted), total least squares,
// ordinary least squares.
int fitMethodRow(FitMethod fit);
FitMethod fitMethodAtRow(int row);

// What the Defaults button sets: the analysis's defaults, but the vertical and the thread count
// stay as they are (they come from the scene and the machine, not from the sliders).
AnalysisOptions defaultsKeepingSetup(const AnalysisOptions& current);

}  // namespace landsite::app
