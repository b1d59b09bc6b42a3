#include "PanelMessages.h"

#include <algorithm>

#include <imgui.h>

#include "PanelWidgets.h"
#include "PrintfText.h"

namespace landsite::app {

std::vector<const StatusMessage*> newestMessages(const std::vector<StatusMessage>& messages,
                                                 std::size_t most) {
    std::vector<const StatusMessage*> newest;
    const std::size_t first = messages.size() > most ? messages.size() - most : 0;
    for (std::size_t k = messages.size(); k-- > first;) newest.push_back(&messages[k]);
    return newest;
}

StatusLine statusLineShown(bool loading, const std::vector<StatusMessage>& messages, bool scene_open,
                           std::chrono::steady_clock::time_point now) {
    const bool fresh = !messages.empty() &&
                       std::chrono::duration<double>(now - messages.back().when).count() < kToastSeconds;
    if (loading) return StatusLine::Progress;
    if (fresh) return StatusLine::Message;
    if (!scene_open) return StatusLine::OpenHint;
    return StatusLine::State;
}

std::string progressLine(const ViewerSession::LoadProgress& progress) {
    return printfText("%s %s (%s)\xE2\x80\xA6 %.1f s", progress.analysing ? "Analysing" : "Reading",
                      progress.path.filename().string().c_str(), formatSize(progress.bytes).c_str(),
                      progress.seconds);
}

std::string statusBarText(const std::string& scene_name, const GridAnalysis* analysis) {
    if (!analysis) return scene_name + "  |  analysing\xE2\x80\xA6  |  H: help";
    const std::size_t sites = analysis->sites.size();
    std::string text = printfText("%s  |  %zu cells: %d safe, %d unsafe, %d unknown  |  %zu site%s", scene_name.c_str(),
                                  analysis->cells.size(), analysis->count(Verdict::Safe),
                                  analysis->count(Verdict::Unsafe), analysis->count(Verdict::Unknown), sites,
                                  sites == 1 ? "" : "s");
    // Top picks (F5) draws the place nearest to a site and what stops it.
    if (sites == 0 && analysis->nearest_miss) text += " (F5 shows why)";
    if (analysis->ground.valid)
        text += printfText("  |  ground tilted %.1f\xC2\xB0 from the camera axis, %.0f %% of the points",
                           analysis->ground.camera_tilt_deg, 100.0 * analysis->ground_support);
    else
        text += "  |  no ground found";
    if (const std::size_t n = analysis->warnings.size()) text += printfText("  |  %zu warning%s (Messages)", n, n == 1 ? "" : "s");
    return text + "  |  H: help";
}

void drawMessages(const ViewerSession& session) {
    if (!ImGui::CollapsingHeader("Messages")) return;
    for (const StatusMessage* message : newestMessages(session.messages())) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(message->error ? kErrorText : kMutedText, "%s", message->text.c_str());
        ImGui::PopTextWrapPos();
    }
}

StatusOverlay drawStatusOverlay(const ViewerSession& session, float view_x, float view_width,
                                float window_height) {
    const auto progress = session.loadProgress();
    const StatusLine shown = statusLineShown(progress.has_value(), session.messages(), session.scene() != nullptr,
                                             std::chrono::steady_clock::now());
    StatusOverlay overlay;
    ImVec4 colour = kMutedText;
    if (shown == StatusLine::Progress) {
        overlay.text = progressLine(*progress);
        colour = ImVec4(1, 1, 1, 1);
    } else if (shown == StatusLine::Message) {
        const StatusMessage& m = session.messages().back();
        overlay.text = m.text;
        colour = m.error ? kErrorText : ImVec4(0.9f, 0.92f, 0.95f, 1.0f);
    } else if (shown == StatusLine::State) {
        overlay.text = statusBarText(session.scenePath().filename().string(), session.analysis());
    } else {
        overlay.text = "Open a data set: type its path in the panel, pick it in the browser, "
                       "or drop it on the window.  H: keys";
    }

    const float pad = ImGui::GetFontSize();
    ImGui::SetNextWindowPos(ImVec2(view_x + view_width * 0.5f, window_height - pad), ImGuiCond_Always,
                            ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(view_width - 2 * pad, window_height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoInputs;
    if (ImGui::Begin("##status", nullptr, flags)) {
        // Long lines wrap within the view rather than being cut at its edge.
        ImGui::PushTextWrapPos(std::max(pad, view_width - 3 * pad));
        if (shown == StatusLine::Progress)
            ImGui::TextUnformatted(overlay.text.c_str());
        else
            ImGui::TextColored(colour, "%s", overlay.text.c_str());
        ImGui::PopTextWrapPos();
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    ImGui::End();
    overlay.rect = {pos.x, pos.y, pos.x + size.x, pos.y + size.y};
    return overlay;
}

}  // namespace landsite::app
