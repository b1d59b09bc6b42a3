#include "PanelViewSection.h"

#include <imgui.h>

#include "PanelWidgets.h"

namespace landsite::app {

const char* colorModeLabel(ColorMode mode) {
    switch (mode) {
        case ColorMode::Slope: return "Slope  (F1)";
        case ColorMode::Neighbor: return "Neighbour angle  (F2)";
        case ColorMode::Threshold: return "Verdict  (F3)";
        case ColorMode::Kurtosis: return "Kurtosis  (F4)";
        case ColorMode::TopPicks: return "Top picks  (F5)";
        case ColorMode::Elevation: return "Map: height  (F6)";
        case ColorMode::PSafe: return "Map: p_safe  (F7)";
        case ColorMode::Unseen: return "Map: unseen  (F8)";
    }
    return "";
}

const char* maxPointsFormat(int max_points) { return max_points == 0 ? "all" : "%d"; }

std::string pointBudgetLine(const std::string& reason, int max_points) {
    if (max_points <= 0) return "";
    return (reason.empty() ? std::string() : reason + ": ") + "3D view limited to " + std::to_string(max_points) +
           " points";
}

void drawViewSection(ViewerSession& session, const PanelState& panel, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ViewState& view = session.view();

    rowLabel("View");
    if (ImGui::RadioButton("2D  (2)", view.mode == ViewMode::View2D)) view.mode = ViewMode::View2D;
    ImGui::SameLine();
    if (ImGui::RadioButton("3D  (3)", view.mode == ViewMode::View3D)) view.mode = ViewMode::View3D;

    rowLabel("Colour by");
    if (ImGui::BeginCombo("##color", colorModeLabel(view.color))) {
        for (ColorMode mode : kColorModes)
            if (ImGui::Selectable(colorModeLabel(mode), view.color == mode)) view.color = mode;
        ImGui::EndCombo();
    }
    rowLabel("Point size");
    ImGui::SliderFloat("##pointsize", &view.point_size, 1.0f, 16.0f, "%.0f px  (+/-)",
                       ImGuiSliderFlags_AlwaysClamp);
    rowLabel("Max points");
    ImGui::SliderInt("##maxpoints", &view.max_points, 0, 500000, maxPointsFormat(view.max_points),
                     ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A budget for the 3D view: at most this many points are drawn, evenly thinned (0: all).");
    // What the budget is now, not what it was at start: set to all, the line goes.
    if (const std::string line = pointBudgetLine(panel.point_budget_reason, view.max_points); !line.empty())
        ImGui::TextColored(kMutedText, "%s", line.c_str());
    rowLabel("Tint");
    ImGui::SliderFloat("##tint", &view.tint_opacity, 0.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    helpMarker("How strongly the colour mode tints the image in the 2D view (0: the bare image).");

    ImGui::Checkbox("3D overlay in 2D  (5)", &view.overlay3d);
    ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.55f);
    ImGui::Checkbox("Planes  (B)", &view.show_planes);
    ImGui::Checkbox("Perspective  (P)", &view.camera.perspective);
    ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.55f);
    ImGui::Checkbox("Colour bar", &view.show_color_bar);

    if (ImGui::Button("Reset view  (0)")) requests.reset_view = true;
}

}  // namespace landsite::app
