#include "PanelWidgets.h"

namespace landsite::app {

ImVec4 toImVec4(const Rgba& c) { return {c.r, c.g, c.b, c.a}; }

void sectionGap() {
    ImGui::Spacing();
}

void rowLabel(const char* label) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(ImGui::GetFontSize() * 8.5f);
    ImGui::SetNextItemWidth(-1);
}

void helpMarker(const char* text) {
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

}  // namespace landsite::app
