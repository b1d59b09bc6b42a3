#include "ViewerPanel.h"

#include <cmath>

#include <imgui.h>

#include "PanelAnalysisSection.h"
#include "PanelFileSection.h"
#include "PanelKeyTable.h"
#include "PanelMessages.h"
#include "PanelSelectionSection.h"
#include "PanelTimingSection.h"
#include "PanelViewSection.h"
#include "PanelWidgets.h"
#include "PrintfText.h"

namespace landsite::app {

std::string progressBarText(const ViewerSession::LoadProgress& progress) {
    return printfText("%s %s  %.1f s", progress.analysing ? "analysing" : "reading",
                      progress.path.filename().string().c_str(), progress.seconds);
}

float progressBarSweep(double seconds) { return static_cast<float>(std::fmod(seconds, 1.5) / 1.5); }

PanelRequests drawPanel(ViewerSession& session, PanelState& panel, const FrameStats& stats,
                        float window_height) {
    PanelRequests requests;
    if (!panel.visible) return requests;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(panel.width, window_height), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelMinWidth, window_height), ImVec2(900, window_height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("landsite##panel", nullptr, flags)) {
        ImGui::TextColored(kAccent, "landsite");
        ImGui::SameLine();
        if (session.scene())
            ImGui::TextColored(kMutedText, "%s", session.sceneName().c_str());
        else
            ImGui::TextColored(kMutedText, "no scene open");
        if (auto progress = session.loadProgress()) {
            // The reader reports no fraction: the bar sweeps to show it is alive.
            ImGui::ProgressBar(progressBarSweep(progress->seconds), ImVec2(-1, 0),
                               progressBarText(*progress).c_str());
        }
        ImGui::Separator();
        drawFileSection(session, panel, requests);
        sectionGap();
        drawAnalysisSection(session, panel);
        sectionGap();
        drawViewSection(session, panel, requests);
        sectionGap();
        drawSelectionSection(session);
        sectionGap();
        drawTimingSection(session, stats);
        if (ImGui::CollapsingHeader("Keys and mouse")) drawKeyTable(0);
        drawMessages(session);
        panel.width = ImGui::GetWindowWidth();
    }
    ImGui::End();
    return requests;
}

}  // namespace landsite::app
