// The panel's look: DejaVu Sans, a dark theme with blue accents, rounded frames, scaled for HiDPI.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <imgui.h>

#include "ViewerPanel.h"

namespace landsite::app {

void styleImGui(float content_scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written next to wherever the viewer was started
    const float scale = std::max(1.0f, content_scale);

    // DejaVu Sans where the system has it (Debian's fonts-dejavu-core), else ImGui's own font.
    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0391, 0x03C9, 0x2013, 0x2026, 0x2190, 0x2193, 0};
    for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                             "/usr/share/fonts/TTF/DejaVuSans.ttf",
                             "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec) &&
            io.Fonts->AddFontFromFileTTF(path, std::round(15.0f * scale), nullptr, kRanges))
            break;
    }
    if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();

    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.ChildRounding = 4.0f;
    style.FrameRounding = 4.0f;
    style.GrabRounding = 4.0f;
    style.PopupRounding = 4.0f;
    style.ScrollbarRounding = 6.0f;
    style.TabRounding = 4.0f;
    style.WindowPadding = ImVec2(12, 10);
    style.FramePadding = ImVec2(8, 4);
    style.ItemSpacing = ImVec2(8, 6);
    style.WindowBorderSize = 0.0f;
    style.ScaleAllSizes(scale);

    ImVec4* c = style.Colors;
    c[ImGuiCol_WindowBg] = ImVec4(0.11f, 0.12f, 0.14f, 1.0f);
    c[ImGuiCol_ChildBg] = ImVec4(0.08f, 0.09f, 0.10f, 1.0f);
    c[ImGuiCol_PopupBg] = ImVec4(0.10f, 0.11f, 0.13f, 0.97f);
    c[ImGuiCol_Header] = ImVec4(0.20f, 0.25f, 0.33f, 1.0f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.25f, 0.33f, 0.45f, 1.0f);
    c[ImGuiCol_HeaderActive] = ImVec4(0.28f, 0.40f, 0.58f, 1.0f);
    c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.19f, 0.22f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.25f, 0.30f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.25f, 0.30f, 0.38f, 1.0f);
    c[ImGuiCol_Button] = ImVec4(0.20f, 0.27f, 0.38f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.26f, 0.36f, 0.52f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(0.30f, 0.44f, 0.66f, 1.0f);
    c[ImGuiCol_SliderGrab] = ImVec4(0.36f, 0.58f, 0.92f, 1.0f);
    c[ImGuiCol_SliderGrabActive] = ImVec4(0.50f, 0.70f, 1.0f, 1.0f);
    c[ImGuiCol_CheckMark] = ImVec4(0.50f, 0.72f, 1.0f, 1.0f);
    c[ImGuiCol_Separator] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
    c[ImGuiCol_TableRowBgAlt] = ImVec4(1.0f, 1.0f, 1.0f, 0.03f);
}

}  // namespace landsite::app
