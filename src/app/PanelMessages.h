#pragma once
// What the viewer says: the panel's Messages section (the newest first) and the line over the
// view (the load's progress, the newest message for a few seconds, or how to open a data set).
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "ViewerPanel.h"

namespace landsite::app {

void drawMessages(const ViewerSession& session);

// How long the newest message stays over the view.
inline constexpr double kToastSeconds = 5.0;

// The Messages section's messages: the newest `most`, newest first.
std::vector<const StatusMessage*> newestMessages(const std::vector<StatusMessage>& messages,
                                                 std::size_t most = 12);

// What the line over the view shows: the load's progress (over all else), the newest message
// while it is fresh (under kToastSeconds old), with no scene open how to open one, and else the
// scene's state (statusBarText), which stays.
enum class StatusLine { Progress, Message, OpenHint, State };
StatusLine statusLineShown(bool loading, const std::vector<StatusMessage>& messages, bool scene_open,
                           std::chrono::steady_clock::time_point now);

// The progress line, e.g. "Reading ramp.ppm (1.2 MB)… 0.8 s".
std::string progressLine(const ViewerSession::LoadProgress& progress);

// The persistent status of an open scene: its name, the cells by verdict, the sites, the ground's
// tilt from the camera axis and its support, how many warnings the Messages section holds, and
// the key for help. "ramp.ppm | 900 cells: 812 safe, 60 unsafe, 28 unknown | 3 sites | ground
// tilted 2.1° from the camera axis, 91 % of the points | 1 warning | H: help"; "analysing…" for
// a scene whose analysis is not there yet.
std::string statusBarText(const std::string& scene_name, const GridAnalysis* analysis);

}  // namespace landsite::app
