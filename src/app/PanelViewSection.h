#pragma once
// The panel's View section: 2D or 3D, what colours the cells, point size and budget, the tint,
// the overlays and the reset of the camera.
#include <string>

#include "ViewerPanel.h"

namespace landsite::app {

void drawViewSection(ViewerSession& session, const PanelState& panel, PanelRequests& requests);

// The colour combo's row for a mode, with its key, e.g. "Verdict  (F3)".
const char* colorModeLabel(ColorMode mode);

// The Max points slider's format: "all" for 0 (no budget), else the number.
const char* maxPointsFormat(int max_points);

// The line under the slider for the budget as it is now: "software GL (llvmpipe): 3D view limited
// to 150000 points" (`reason` may be empty); empty without a budget (0: all).
std::string pointBudgetLine(const std::string& reason, int max_points);

}  // namespace landsite::app
