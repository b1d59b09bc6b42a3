#include "PanelKeyTable.h"

#include <algorithm>

#include <imgui.h>

#include "PanelWidgets.h"

namespace landsite::app {

std::size_t firstViewerOwnBinding(std::span<const KeyBinding> bindings) {
    const auto first = std::find_if(bindings.begin(), bindings.end(),
                                    [](const KeyBinding& binding) { return !binding.from_table1; });
    return static_cast<std::size_t>(first - bindings.begin());
}

OverlaySize helpOverlaySize(float font_size, float view_width, float window_height) {
    return {std::max(200.0f, std::min(view_width - 2 * font_size, font_size * 40.0f)),
            std::max(150.0f, std::min(window_height - 2 * font_size, font_size * 44.0f))};
}

void drawKeyTable(float width) {
    if (!ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit, ImVec2(width, 0)))
        return;
    // Table 1's rows, then a gap, then the viewer's own.
    const std::span<const KeyBinding> bindings = keyBindings();
    float input_width = 0;
    for (const KeyBinding& binding : bindings)
        input_width = std::max(input_width, ImGui::CalcTextSize(binding.input).x);
    ImGui::TableSetupColumn("Input", ImGuiTableColumnFlags_WidthFixed, input_width);
    ImGui::TableSetupColumn("Effect", ImGuiTableColumnFlags_WidthStretch);
    const std::size_t gap_before = firstViewerOwnBinding(bindings);
    for (std::size_t k = 0; k < bindings.size(); ++k) {
        if (k == gap_before) ImGui::TableNextRow(0, ImGui::GetTextLineHeight() * 0.6f);
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(kAccent, "%s", bindings[k].input);
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", bindings[k].effect);
    }
    ImGui::EndTable();
}

void drawHelpOverlay(ViewState& view, float view_x, float view_width, float window_height) {
    if (!view.show_help) return;
    // A fixed size (the table scrolls when the window is short): an auto-fitting window around a
    // table of wrapped text has no size to settle on.
    const OverlaySize size = helpOverlaySize(ImGui::GetFontSize(), view_width, window_height);
    ImGui::SetNextWindowPos(ImVec2(view_x + view_width * 0.5f, window_height * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(size.width, size.height), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.94f);
    bool open = true;
    if (ImGui::Begin("Keys and mouse  (H to close)", &open,
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) {
        ImGui::TextColored(kMutedText, "Table 1 of the thesis first, then the viewer's own keys.");
        drawKeyTable(0);
    }
    ImGui::End();
    if (!open) view.show_help = false;
}

}  // namespace landsite::app
