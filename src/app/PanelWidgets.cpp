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

namespace landsite::app {

std::string elideFront(const std::string& text, float max_width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= max_width) return text;
    static const char kEllipsis[] = "...";  // ImGui's own font has no U+2026
    const float room = max_width - ImGui::CalcTextSize(kEllipsis).x;
    // The tail widens as its start moves left; take the widest that fits.
    std::size_t start = text.size();
    for (std::size_t i = text.size(); i-- > 0;) {
        if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // inside a character
        if (ImGui::CalcTextSize(text.c_str() + i, text.c_str() + text.size()).x > room) break;
        start = i;
    }
    return kEllipsis + text.substr(start);
}

}  // namespace landsite::app
