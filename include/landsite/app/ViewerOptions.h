#pragma once
// What `landsite view` asks of the window.
#include <filesystem>
#include <optional>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/app/ViewerSession.h"

namespace landsite::app {

// About 100 ms a 3D frame on llvmpipe (docs/performance.md "Rendering").
constexpr int kSoftwareGlPointBudget = 150000;

struct ViewerOptions {
    std::filesystem::path scene;       // opened at start; empty: an empty window
    AnalysisOptions analysis;          // the limits to start with
    int width = 1400, height = 860;    // the window, screen coordinates
    std::filesystem::path output_dir = ".";  // screenshots (F12 / K) and saved data sets (O)
    // unset: the renderer's built-in shaders; else a folder of .vert and .frag files replacing them
    std::optional<std::filesystem::path> shader_dir;
    bool vsync = true;
    std::optional<CaptureSetup> capture;  // --source: what C and L take frames from
    // The 3D view's point budget (ViewState::max_points; 0: every point). Unset: every point, or
    // kSoftwareGlPointBudget on a software GL driver, where drawing them all is too slow.
    std::optional<int> max_points;

    // For tests and scripts: close after this many frames (0: when the user closes the window),
    // and write the view state and selection as JSON to `report_state` on the way out.
    int exit_after_frames = 0;
    std::filesystem::path report_state;

    // Throws OptionsError naming what is wrong: a size below 320x240 or above 16384, a scene or
    // output folder that does not exist, a report file that exists already, a negative point
    // budget.
    void check() const;
};

}  // namespace landsite::app
