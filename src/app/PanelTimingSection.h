#pragma once
// The panel's Timing section: the scene's size, how long reading, analysis and a frame take and,
// once a frame was captured, its stages.
#include <string>
#include <vector>

#include "ViewerPanel.h"

namespace landsite::app {

void drawTimingSection(const ViewerSession& session, const FrameStats& stats);

// The section's lines, top to bottom, e.g. "Read          12.5 ms".
std::vector<std::string> timingLines(const ViewerSession& session, const FrameStats& stats);

}  // namespace landsite::app
