#pragma once
// The panel's File section: the path field, a small folder browser, save, capture, live and
// screenshot. The browser's listing and its labels are worked out apart from ImGui.
#include <chrono>
#include <string>

#include "ViewerPanel.h"

namespace landsite::app {

void drawFileSection(ViewerSession& session, PanelState& panel, PanelRequests& requests);

// Lists panel.folder when it differs from the folder listed last, or the listing is 3 s old or
// more, so that new files (a scene just saved) show up; a folder that cannot be listed leaves no
// entries and its reason in panel.folder_error.
void refreshListing(PanelState& panel, std::chrono::steady_clock::time_point now);

// An entry's line in the browser: a folder's name ends in "/".
std::string browserLabel(const FolderEntry& entry);

// The line under the buttons while live capture runs, e.g. "live 2.5 frames/s; last frame:
// capture 12, stereo 40, analyse 8 ms (Timing)"; stereo is rectify + match + reproject.
std::string liveCaptureLine(double live_fps, const CaptureTimes& times);

}  // namespace landsite::app
