#include "PanelTimingSection.h"

#include <imgui.h>

#include "PrintfText.h"

namespace landsite::app {

std::vector<std::string> timingLines(const ViewerSession& session, const FrameStats& stats) {
    std::vector<std::string> lines;
    if (const Scene* scene = session.scene())
        lines.push_back(printfText("%zu points, %d x %d image", scene->points.size(), scene->width(), scene->height()));
    lines.push_back(printfText("Read       %8.1f ms", session.loadMs()));
    lines.push_back(printfText("Analysis   %8.1f ms", session.analysisMs()));
    // Two figures, each saying what it is: the CPU's work on a frame (input, panel, the draw
    // calls, before the swap), and the time from one frame to the next, which the frame rate is
    // the inverse of (it adds the swap, the driver's queue and any wait for the display).
    lines.push_back(printfText("Frame work %8.2f ms  (CPU)", stats.frame_ms));
    lines.push_back(stats.fps > 0 ? printfText("Frame      %8.2f ms  (%.0f fps)", 1000.0 / stats.fps, stats.fps)
                                  : std::string("Frame           -     (no frame yet)"));
    if (session.capturedFrames() == 0) return lines;
    const CaptureTimes& t = session.captureTimes();
    lines.push_back(printfText("Last captured frame%s", session.live() ? "  (live)" : ""));
    if (session.live()) lines.push_back(printfText("Live rate  %8.1f frames/s", session.liveFps()));
    lines.push_back(printfText("Capture    %8.1f ms", t.capture_ms));
    lines.push_back(printfText("Rectify    %8.1f ms", t.rectify_ms));
    lines.push_back(printfText("Match      %8.1f ms", t.match_ms));
    lines.push_back(printfText("Reproject  %8.1f ms", t.reproject_ms));
    lines.push_back(printfText("Analyse    %8.1f ms", t.analyse_ms));
    return lines;
}

void drawTimingSection(const ViewerSession& session, const FrameStats& stats) {
    if (!ImGui::CollapsingHeader("Timing")) return;
    for (const std::string& line : timingLines(session, stats)) ImGui::TextUnformatted(line.c_str());
}

}  // namespace landsite::app
