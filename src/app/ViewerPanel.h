#pragma once
// The Dear ImGui side of the viewer: the side panel (file, analysis limits, view, selection,
// timings, keys), the help overlay (H), the progress and message lines over the view. Drawn
// between ImGui::NewFrame and ImGui::Render; it changes the session directly and hands back what
// only the window can do.
#include <array>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "landsite/app/FolderListing.h"
#include "landsite/app/InputMap.h"
#include "landsite/app/ViewerSession.h"
#include "landsite/render/ColorBarImage.h"

namespace landsite::app {

// The narrowest the panel may be dragged to: every section must fit in it.
inline constexpr float kPanelMinWidth = 260.0f;

struct PanelState {
    std::string path;                   // the file field
    std::filesystem::path folder;       // what the browser lists
    std::vector<FolderEntry> entries;   // its listing, refreshed when `folder` changes
    std::filesystem::path listed;       // the folder `entries` belong to
    std::chrono::steady_clock::time_point listed_at;  // listed again every few seconds
    std::string folder_error;
    bool focus_file = false;            // key I: open the File section and focus the field
    AnalysisOptions editing;            // the sliders; pushed to the session when one moves
    float width = 360.0f;               // screen coordinates; the view takes the rest
    bool visible = true;                // Tab
    std::string point_budget_reason;    // why the 3D view starts with a point budget ("software GL (llvmpipe)")
    // Where the vehicle's sliders were drawn in the last frame (window coordinates x0, y0, x1,
    // y1): --report-state gives them, so that a test driving the real window can find them.
    std::map<std::string, std::array<float, 4>> item_rects;
};

struct FrameStats {
    double frame_ms = 0;  // CPU time of the last frames' work, averaged
    double fps = 0;
};

// The window's part of what the panel asked for this frame.
struct PanelRequests {
    bool screenshot = false;
    bool capture = false;
    bool reset_view = false;
};

// Sets fonts, colours and rounding once after ImGui::CreateContext (PanelStyle.cpp).
void styleImGui(float content_scale);

// The panel: its heading with the load's progress bar, then its sections, each in its own
// Panel*Section.cpp.
PanelRequests drawPanel(ViewerSession& session, PanelState& panel, const FrameStats& stats,
                        float window_height);

// The progress bar's text under the heading while a load runs, e.g. "reading ramp.ppm  0.8 s",
// and how far along the bar sweeps: a full sweep each 1.5 s, as the reader reports no fraction.
std::string progressBarText(const ViewerSession::LoadProgress& progress);
float progressBarSweep(double seconds);

// The key reference over the view, while view.show_help is on (closing it turns it off;
// PanelKeyTable.cpp).
void drawHelpOverlay(ViewState& view, float view_x, float view_width, float window_height);

// Over the view: the load progress while one runs, and the newest message for a few seconds
// (PanelMessages.cpp). Returns what it shows and the window rectangle it covers (window
// coordinates).
struct StatusOverlay {
    std::string text;
    WindowRect rect;
};
StatusOverlay drawStatusOverlay(const ViewerSession& session, float view_x, float view_width,
                                float window_height);

}  // namespace landsite::app
