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
    lines.push_back(printfText("Frame      %8.2f ms  (%.0f fps)", stats.frame_ms, stats.fps));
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
