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

// What the line over the view shows: nothing, the load's progress (over all else), the newest
// message while it is fresh (under kToastSeconds old), or, with no scene open, how to open one.
enum class StatusLine { None, Progress, Message, OpenHint };
StatusLine statusLineShown(bool loading, const std::vector<StatusMessage>& messages, bool scene_open,
                           std::chrono::steady_clock::time_point now);

// The progress line, e.g. "Reading ramp.ppm (1.2 MB)… 0.8 s".
std::string progressLine(const ViewerSession::LoadProgress& progress);

}  // namespace landsite::app
