#include "PanelFileSection.h"

#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "PanelWidgets.h"
#include "PrintfText.h"

namespace landsite::app {

void refreshListing(PanelState& panel, std::chrono::steady_clock::time_point now) {
    if (panel.listed == panel.folder && now - panel.listed_at < std::chrono::seconds(3)) return;
    panel.listed = panel.folder;
    panel.listed_at = now;
    panel.folder_error.clear();
    try {
        panel.entries = listFolder(panel.folder, true);
    } catch (const std::exception& e) {
        panel.entries.clear();
        panel.folder_error = e.what();
    }
}

std::string browserLabel(const FolderEntry& entry) {
    return entry.is_folder ? entry.name + "/" : entry.name;
}

std::string liveCaptureLine(double live_fps, const CaptureTimes& times) {
    return printfText("live %.1f frames/s; last frame: capture %.0f, stereo %.0f, analyse %.0f ms (Timing)",
                      live_fps, times.capture_ms, times.rectify_ms + times.match_ms + times.reproject_ms,
                      times.analyse_ms);
}

void drawFileSection(ViewerSession& session, PanelState& panel, PanelRequests& requests) {
    if (panel.focus_file) ImGui::SetNextItemOpen(true);
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;

    if (panel.focus_file) {
        ImGui::SetKeyboardFocusHere();
        panel.focus_file = false;
    }
    const float open_width = ImGui::CalcTextSize("Open").x + ImGui::GetStyle().FramePadding.x * 2;
    ImGui::SetNextItemWidth(-open_width - ImGui::GetStyle().ItemSpacing.x);
    // Focused (I, a click), the whole path is selected, so that what is typed replaces it.
    const bool entered = ImGui::InputTextWithHint("##path", "path/to/scene.ppm", &panel.path,
                                                  ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && !panel.path.empty()) session.open(panel.path);

    // A small browser: the folder's sub-folders and data sets; click to fill the field,
    // double-click to open.
    if (panel.folder.empty()) panel.folder = std::filesystem::current_path();
    refreshListing(panel, std::chrono::steady_clock::now());
    if (ImGui::ArrowButton("##up", ImGuiDir_Up) && panel.folder.has_parent_path())
        panel.folder = panel.folder.parent_path();
    ImGui::SameLine();
    // A deep folder's path would run past the panel's edge: its end is kept, the whole path hovered.
    const std::string folder = panel.folder.string();
    const std::string shown = elideFront(folder, ImGui::GetContentRegionAvail().x);
    ImGui::TextColored(kMutedText, "%s", shown.c_str());
    if (shown != folder && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", folder.c_str());
    const float list_height = ImGui::GetTextLineHeightWithSpacing() * 6.5f;
    if (ImGui::BeginChild("##browser", ImVec2(0, list_height), true)) {
        if (!panel.folder_error.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
            ImGui::TextWrapped("%s", panel.folder_error.c_str());  // the reason names the whole path
            ImGui::PopStyleColor();
        }
        if (panel.entries.empty() && panel.folder_error.empty())
            ImGui::TextColored(kMutedText, "no folders or scenes (.ppm, .pcd, .ply) here");
        std::filesystem::path enter;
        for (const FolderEntry& entry : panel.entries) {
            const std::filesystem::path full = panel.folder / entry.name;
            const std::string label = browserLabel(entry);
            const bool selected = !entry.is_folder && panel.path == full.string();
            if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
                if (entry.is_folder) {
                    enter = full;
                } else {
                    panel.path = full.string();
                    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) session.open(full);
                }
            }
            if (!entry.is_folder) {
                const std::string size = formatSize(entry.size);
                ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(size.c_str()).x);
                ImGui::TextColored(kMutedText, "%s", size.c_str());
            }
        }
        if (!enter.empty()) panel.folder = enter;
    }
    ImGui::EndChild();
    ImGui::TextColored(kMutedText, "or drop a file on the window");

    if (ImGui::Button("Save  (O)")) session.save();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Save the scene as <timestamp>.ppm in the output folder");
    ImGui::SameLine();
    if (ImGui::Button("Capture  (C)")) requests.capture = true;
    // On a line of its own with the screenshot: beside Save and Capture it fell past the panel's
    // edge, where it was drawn but never seen.
    if (ImGui::Button("Screenshot  (F12)")) requests.screenshot = true;
    ImGui::SameLine();
    bool live = session.live();
    if (ImGui::Checkbox("Live  (L)", &live)) session.setLive(live);
    if (session.live()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kMutedText);
        ImGui::TextWrapped("%s", liveCaptureLine(session.liveFps(), session.captureTimes()).c_str());
        ImGui::PopStyleColor();
    }
}

}  // namespace landsite::app
