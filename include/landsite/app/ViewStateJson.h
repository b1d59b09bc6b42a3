#pragma once
// The view state as JSON, for `landsite view --report-state` (what a test or a script checks after
// driving the window) and for anyone who wants to restore a view.
#include <nlohmann/json.hpp>

#include "landsite/render/ViewState.h"

namespace landsite::app {

// {"mode": "3d", "color": "threshold", "overlay3d": ..., "camera": {...}, "home": {...},
//  "image": {"zoom": 1, "pan_x": 0, "pan_y": 0}, "selection": [[row, col], ...],
//  "last_selected": [row, col] or null, ...}
nlohmann::json viewStateToJson(const ViewState& view);
nlohmann::json cameraPoseToJson(const CameraPose& pose);
nlohmann::json imageViewToJson(const ImageView& image);

}  // namespace landsite::app
