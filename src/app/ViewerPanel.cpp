#include "ViewerPanel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "landsite/app/CellSummary.h"
#include "landsite/app/Selection.h"
#include "landsite/render/ColorMap.h"
#include "landsite/report/Report.h"

namespace landsite::app {

namespace {

ImVec4 toImVec4(const Rgba& c) { return {c.r, c.g, c.b, c.a}; }

const ImVec4 kMutedText{0.62f, 0.66f, 0.72f, 1.0f};
const ImVec4 kErrorText{1.0f, 0.45f, 0.40f, 1.0f};
const ImVec4 kWarningText{1.0f, 0.80f, 0.35f, 1.0f};
const ImVec4 kAccent{0.36f, 0.62f, 1.0f, 1.0f};

// How long the newest message stays over the view.
constexpr double kToastSeconds = 5.0;

void sectionGap() {
    ImGui::Spacing();
}

// A label on the left, the widget filling the rest of the row: easier to scan than ImGui's
// label-on-the-right default.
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

// Lists the folder when it changes, and every few seconds so that new files (a scene just saved)
// show up.
void refreshListing(PanelState& panel) {
    const auto now = std::chrono::steady_clock::now();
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

void drawFileSection(ViewerSession& session, PanelState& panel, PanelRequests& requests) {
    if (panel.focus_file) ImGui::SetNextItemOpen(true);
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;

    if (panel.focus_file) {
        ImGui::SetKeyboardFocusHere();
        panel.focus_file = false;
    }
    const float open_width = ImGui::CalcTextSize("Open").x + ImGui::GetStyle().FramePadding.x * 2;
    ImGui::SetNextItemWidth(-open_width - ImGui::GetStyle().ItemSpacing.x);
    const bool entered = ImGui::InputTextWithHint("##path", "path/to/scene.ppm", &panel.path,
                                                  ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && !panel.path.empty()) session.open(panel.path);

    // A small browser: the folder's sub-folders and data sets; click to fill the field,
    // double-click to open.
    if (panel.folder.empty()) panel.folder = std::filesystem::current_path();
    refreshListing(panel);
    if (ImGui::ArrowButton("##up", ImGuiDir_Up) && panel.folder.has_parent_path())
        panel.folder = panel.folder.parent_path();
    ImGui::SameLine();
    ImGui::TextColored(kMutedText, "%s", panel.folder.string().c_str());
    const float list_height = ImGui::GetTextLineHeightWithSpacing() * 6.5f;
    if (ImGui::BeginChild("##browser", ImVec2(0, list_height), true)) {
        if (!panel.folder_error.empty()) ImGui::TextColored(kErrorText, "%s", panel.folder_error.c_str());
        if (panel.entries.empty() && panel.folder_error.empty())
            ImGui::TextColored(kMutedText, "no folders or scenes (.ppm, .pcd, .ply) here");
        std::filesystem::path enter;
        for (const FolderEntry& entry : panel.entries) {
            const std::filesystem::path full = panel.folder / entry.name;
            const std::string label = entry.is_folder ? entry.name + "/" : entry.name;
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

    if (ImGui::Button("Save as <timestamp>.ppm  (O)")) session.save();
    ImGui::SameLine();
    if (ImGui::Button("Capture  (C)")) requests.capture = true;
    ImGui::SameLine();
    bool live = session.live();
    if (ImGui::Checkbox("Live  (L)", &live)) session.setLive(live);
    if (session.live()) {
        const CaptureTimes& t = session.captureTimes();
        ImGui::PushStyleColor(ImGuiCol_Text, kMutedText);
        ImGui::TextWrapped("live %.1f frames/s; last frame: capture %.0f, stereo %.0f, analyse %.0f ms (Timing)",
                           session.liveFps(), t.capture_ms, t.rectify_ms + t.match_ms + t.reproject_ms, t.analyse_ms);
        ImGui::PopStyleColor();
    }
    if (ImGui::Button("Screenshot  (F12)")) requests.screenshot = true;
}

void drawVerdictCounts(const GridAnalysis& analysis) {
    const int safe = analysis.count(Verdict::Safe);
    const int unsafe = analysis.count(Verdict::Unsafe);
    const int unknown = analysis.count(Verdict::Unknown);
    ImGui::TextColored(toImVec4(kSafeColor), "%d safe", safe);
    ImGui::SameLine();
    ImGui::TextColored(toImVec4(kUnsafeColor), "%d unsafe", unsafe);
    ImGui::SameLine();
    ImGui::TextColored(toImVec4(kUnknownColor), "%d unknown", unknown);
    ImGui::SameLine();
    ImGui::TextColored(kMutedText, "| %zu sites", analysis.sites.size());
    // What the vertical is, whether to trust it, and why there is no site: the summary's lines.
    ImGui::PushStyleColor(ImGuiCol_Text, kMutedText);
    ImGui::TextWrapped("Ground: %s", describeGround(analysis).c_str());
    ImGui::PopStyleColor();
    ImGui::PushStyleColor(ImGuiCol_Text, kWarningText);
    for (const std::string& warning : analysis.warnings) ImGui::TextWrapped("Warning: %s", warning.c_str());
    if (analysis.sites.empty()) ImGui::TextWrapped("No landing site: %s", explainNoSite(analysis).c_str());
    ImGui::PopStyleColor();
}

void drawAnalysisSection(ViewerSession& session, PanelState& panel) {
    if (!ImGui::CollapsingHeader("Analysis", ImGuiTreeNodeFlags_DefaultOpen)) return;
    AnalysisOptions& o = panel.editing;
    bool changed = false;

    int grid[2] = {o.rows, o.cols};
    rowLabel("Grid rows x cols");
    if (ImGui::SliderInt2("##grid", grid, 1, 100, "%d", ImGuiSliderFlags_AlwaysClamp)) {
        o.rows = grid[0];
        o.cols = grid[1];
        changed = true;
    }
    helpMarker("The image is divided into rows x columns cells; a plane is fitted to each. "
               "Ctrl+click a slider to type a value.");

    int fit = o.fit == FitMethod::Disparity ? 0 : o.fit == FitMethod::Tls ? 1 : 2;
    rowLabel("Plane fit");
    if (ImGui::Combo("##fit", &fit, "disparity (noise-weighted)\0total least squares\0ordinary (thesis eq. 16)\0")) {
        o.fit = fit == 0 ? FitMethod::Disparity : fit == 1 ? FitMethod::Tls : FitMethod::Ols;
        changed = true;
    }

    const double slope_min = 0.5, slope_max = 90, neighbor_max = 180;
    const double residual_min = 0.001, residual_max = 1.0;
    const double confidence_min = 0, confidence_max = 5;
    rowLabel("Max slope");
    changed |= ImGui::SliderScalar("##slope", ImGuiDataType_Double, &o.max_slope_deg, &slope_min,
                                   &slope_max, "%.1f\xC2\xB0", ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A safe cell's plane is at most this steep (the thesis used 25\xC2\xB0).");
    rowLabel("Max neighbour");
    changed |= ImGui::SliderScalar("##neighbor", ImGuiDataType_Double, &o.max_neighbor_deg, &slope_min,
                                   &neighbor_max, "%.1f\xC2\xB0", ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Largest mean angle between a cell's plane and its neighbours' (the thesis's "
               "\"average adjacent\", 25\xC2\xB0).");
    rowLabel("Max roughness");
    changed |= ImGui::SliderScalar("##residual", ImGuiDataType_Double, &o.max_residual_m, &residual_min,
                                   &residual_max, "%.3f m",
                                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Largest roughness of a safe cell (--max-residual): how far the cell's 3x3-pixel "
               "means stray from its plane. Bumps taller than this are unsafe.");
    rowLabel("Min points");
    changed |= ImGui::SliderInt("##minpoints", &o.min_points, 4, 500, "%d",
                                ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Cells with fewer points are unknown, never safe.");
    rowLabel("Slope confidence");
    changed |= ImGui::SliderScalar("##confidence", ImGuiDataType_Double, &o.slope_confidence,
                                   &confidence_min, &confidence_max, "%.1f \xCF\x83",
                                   ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A safe cell needs slope + k\xC2\xB7sigma within the limit: thin data must show the "
               "cell is flat. 0 is the thesis's test.");

    if (ImGui::Button("Defaults")) {
        AnalysisOptions defaults;
        defaults.up = o.up;
        defaults.threads = o.threads;
        o = defaults;
        changed = true;
    }
    ImGui::SameLine();
    if (session.analysing())
        ImGui::TextColored(kAccent, "analysing\xE2\x80\xA6");
    else if (session.analysis())
        ImGui::TextColored(kMutedText, "%.0f ms", session.analysisMs());
    if (const GridAnalysis* analysis = session.analysis()) drawVerdictCounts(*analysis);
    if (changed) session.setOptions(o);
}

const char* colorModeLabel(ColorMode mode) {
    switch (mode) {
        case ColorMode::Slope: return "Slope  (F1)";
        case ColorMode::Neighbor: return "Neighbour angle  (F2)";
        case ColorMode::Threshold: return "Verdict  (F3)";
        case ColorMode::Kurtosis: return "Kurtosis  (F4)";
        case ColorMode::TopPicks: return "Top picks  (F5)";
    }
    return "";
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
        for (ColorMode mode : {ColorMode::Slope, ColorMode::Neighbor, ColorMode::Threshold,
                               ColorMode::Kurtosis, ColorMode::TopPicks})
            if (ImGui::Selectable(colorModeLabel(mode), view.color == mode)) view.color = mode;
        ImGui::EndCombo();
    }
    rowLabel("Point size");
    ImGui::SliderFloat("##pointsize", &view.point_size, 1.0f, 16.0f, "%.0f px  (+/-)",
                       ImGuiSliderFlags_AlwaysClamp);
    rowLabel("Max points");
    ImGui::SliderInt("##maxpoints", &view.max_points, 0, 500000, view.max_points == 0 ? "all" : "%d",
                     ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A budget for the 3D view: at most this many points are drawn, evenly thinned (0: all).");
    if (!panel.point_budget_note.empty()) ImGui::TextColored(kMutedText, "%s", panel.point_budget_note.c_str());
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

void drawCellTable(const CellResult& cell) {
    if (!ImGui::BeginTable("##cell", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
    const auto row = [](const char* name, const char* fmt, auto... values) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(kMutedText, "%s", name);
        ImGui::TableNextColumn();
        ImGui::Text(fmt, values...);
    };
    const auto na = [](const char* name) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(kMutedText, "%s", name);
        ImGui::TableNextColumn();
        ImGui::TextColored(kMutedText, "n/a");
    };
    if (cell.has_plane) {
        row("Slope", "%.2f\xC2\xB0  \xC2\xB1 %.2f\xC2\xB0", cell.slope_deg, cell.slope_sigma_deg);
        if (cell.neighbor_deg) row("Neighbour angle", "%.2f\xC2\xB0", *cell.neighbor_deg);
        else na("Neighbour angle");
        if (cell.kurtosis) row("Kurtosis", "%.2f", *cell.kurtosis);
        else na("Kurtosis");
        row("Roughness", "%.1f mm", cell.roughness_m * 1000.0);
        row("RMS residual", "%.1f mm", cell.rms_m * 1000.0);
        row("Max residual", "%.1f mm", cell.max_residual_m * 1000.0);
        row("Roughness", "%.1f mm", cell.roughness_m * 1000.0);
        row("Size", "%.2f x %.2f m", cell.size_m.x(), cell.size_m.y());
        row("Centre", "%.2f, %.2f, %.2f m", cell.centroid.x(), cell.centroid.y(), cell.centroid.z());
    } else {
        na("Slope");
    }
    row("Points", "%d", cell.points);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(kMutedText, "Verdict");
    ImGui::TableNextColumn();
    const Rgba color = cell.verdict == Verdict::Safe     ? kSafeColor
                       : cell.verdict == Verdict::Unsafe ? kUnsafeColor
                                                         : kUnknownColor;
    ImGui::TextColored(toImVec4(color), "%s", toString(cell.verdict));
    for (const std::string& reason : reasonNames(cell.reasons)) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TableNextColumn();
        ImGui::TextColored(kMutedText, "%s", reason.c_str());
    }
    ImGui::EndTable();
}

void drawSelectionSection(ViewerSession& session) {
    if (!ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ViewState& view = session.view();
    const GridAnalysis* analysis = session.analysis();

    ImGui::Checkbox("Sticky  (T)", &view.sticky_selection);
    helpMarker("On: each click adds or removes a cell. Off: a click selects just that cell.");
    ImGui::SameLine();
    ImGui::BeginDisabled(analysis == nullptr);
    if (ImGui::Button("Select safe  (M)") && analysis) selectSafeCells(view, *analysis);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(view.selection.empty());
    if (ImGui::Button("Clear")) {
        view.selection.clear();
        view.has_last_selected = false;
    }
    ImGui::EndDisabled();
    ImGui::TextColored(kMutedText, "%zu cell%s selected", view.selection.size(),
                       view.selection.size() == 1 ? "" : "s");

    if (analysis && view.has_last_selected) {
        const auto [r, c] = view.last_selected;
        if (r < analysis->rows() && c < analysis->cols()) {
            ImGui::TextColored(kAccent, "Cell (%d, %d)%s", r, c,
                               view.selection.count(view.last_selected) ? "" : "  (deselected)");
            drawCellTable(analysis->cell(r, c));
        }
    } else {
        ImGui::TextColored(kMutedText, "Click a cell to see its figures.");
    }

    if (analysis && !analysis->sites.empty() && ImGui::TreeNode("Landing sites")) {
        if (ImGui::BeginTable("##sites", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("#");
            ImGui::TableSetupColumn("Ground (u, v)");
            ImGui::TableSetupColumn("Clear r");
            ImGui::TableSetupColumn("Away");
            ImGui::TableSetupColumn("Score");
            ImGui::TableHeadersRow();
            for (const LandingSite& site : analysis->sites) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                char label[32];
                std::snprintf(label, sizeof label, "%d##site", site.rank);
                ImGui::PushID(site.rank);
                const bool chosen = view.has_last_selected && view.last_selected == CellId{site.row, site.col};
                if (ImGui::Selectable(label, chosen, ImGuiSelectableFlags_SpanAllColumns)) {
                    // Clicking a site selects the cell under its centre as a click on the view
                    // would, but never deselects it: the row is a way to find the place, not a toggle.
                    const CellId id{site.row, site.col};
                    if (view.selection.count(id)) {
                        view.has_last_selected = true;
                        view.last_selected = id;
                    } else {
                        clickCell(view, id);
                    }
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", describeSite(site).c_str());
                ImGui::PopID();
                const SiteColumns columns = siteColumns(site);
                for (const std::string* text : {&columns.ground, &columns.clear_radius, &columns.distance, &columns.score}) {
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(text->c_str());
                }
            }
            ImGui::EndTable();
        }
        ImGui::TextColored(kMutedText, "(u, v) in metres from below the camera");
        ImGui::TreePop();
    }
}

void drawTimingSection(const ViewerSession& session, const FrameStats& stats) {
    if (!ImGui::CollapsingHeader("Timing")) return;
    if (const Scene* scene = session.scene())
        ImGui::Text("%zu points, %d x %d image", scene->points.size(), scene->width(), scene->height());
    ImGui::Text("Read       %8.1f ms", session.loadMs());
    ImGui::Text("Analysis   %8.1f ms", session.analysisMs());
    ImGui::Text("Frame      %8.2f ms  (%.0f fps)", stats.frame_ms, stats.fps);
    if (session.capturedFrames() == 0) return;
    const CaptureTimes& t = session.captureTimes();
    ImGui::Text("Last captured frame%s", session.live() ? "  (live)" : "");
    if (session.live()) ImGui::Text("Live rate  %8.1f frames/s", session.liveFps());
    ImGui::Text("Capture    %8.1f ms", t.capture_ms);
    ImGui::Text("Rectify    %8.1f ms", t.rectify_ms);
    ImGui::Text("Match      %8.1f ms", t.match_ms);
    ImGui::Text("Reproject  %8.1f ms", t.reproject_ms);
    ImGui::Text("Analyse    %8.1f ms", t.analyse_ms);
}

void drawKeyTable(float width) {
    if (!ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit, ImVec2(width, 0)))
        return;
    // Table 1's rows, then a gap, then the viewer's own.
    float input_width = 0;
    for (const KeyBinding& binding : keyBindings())
        input_width = std::max(input_width, ImGui::CalcTextSize(binding.input).x);
    ImGui::TableSetupColumn("Input", ImGuiTableColumnFlags_WidthFixed, input_width);
    ImGui::TableSetupColumn("Effect", ImGuiTableColumnFlags_WidthStretch);
    bool in_table1 = true;
    for (const KeyBinding& binding : keyBindings()) {
        if (in_table1 && !binding.from_table1) {
            in_table1 = false;
            ImGui::TableNextRow(0, ImGui::GetTextLineHeight() * 0.6f);
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(kAccent, "%s", binding.input);
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", binding.effect);
    }
    ImGui::EndTable();
}

void drawMessages(const ViewerSession& session) {
    if (!ImGui::CollapsingHeader("Messages")) return;
    const auto& messages = session.messages();
    const std::size_t first = messages.size() > 12 ? messages.size() - 12 : 0;
    for (std::size_t k = messages.size(); k-- > first;) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(messages[k].error ? kErrorText : kMutedText, "%s", messages[k].text.c_str());
        ImGui::PopTextWrapPos();
    }
}

}  // namespace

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

PanelRequests drawPanel(ViewerSession& session, PanelState& panel, const FrameStats& stats,
                        float window_height) {
    PanelRequests requests;
    if (!panel.visible) return requests;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(panel.width, window_height), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(260, window_height), ImVec2(900, window_height));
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
            char overlay[160];
            std::snprintf(overlay, sizeof overlay, "%s %s  %.1f s",
                          progress->analysing ? "analysing" : "reading",
                          progress->path.filename().string().c_str(), progress->seconds);
            // The reader reports no fraction: the bar sweeps to show it is alive.
            const float sweep = static_cast<float>(std::fmod(progress->seconds, 1.5) / 1.5);
            ImGui::ProgressBar(sweep, ImVec2(-1, 0), overlay);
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

void drawHelpOverlay(ViewState& view, float view_x, float view_width, float window_height) {
    if (!view.show_help) return;
    // A fixed size (the table scrolls when the window is short): an auto-fitting window around a
    // table of wrapped text has no size to settle on.
    const float font = ImGui::GetFontSize();
    const float width = std::max(200.0f, std::min(view_width - 2 * font, font * 40.0f));
    const float height = std::max(150.0f, std::min(window_height - 2 * font, font * 44.0f));
    ImGui::SetNextWindowPos(ImVec2(view_x + view_width * 0.5f, window_height * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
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

void drawStatusOverlay(const ViewerSession& session, float view_x, float view_width,
                       float window_height) {
    const auto& messages = session.messages();
    const auto progress = session.loadProgress();
    const bool fresh = !messages.empty() &&
                       std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                     messages.back().when).count() < kToastSeconds;
    const bool empty = session.scene() == nullptr && !progress;
    if (!fresh && !progress && !empty) return;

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
        if (progress) {
            ImGui::Text("%s %s (%s)\xE2\x80\xA6 %.1f s", progress->analysing ? "Analysing" : "Reading",
                        progress->path.filename().string().c_str(), formatSize(progress->bytes).c_str(),
                        progress->seconds);
        } else if (fresh) {
            const StatusMessage& m = messages.back();
            ImGui::TextColored(m.error ? kErrorText : ImVec4(0.9f, 0.92f, 0.95f, 1.0f), "%s", m.text.c_str());
        } else {
            ImGui::TextColored(kMutedText,
                               "Open a data set: type its path in the panel, pick it in the browser, "
                               "or drop it on the window.  H: keys");
        }
    }
    ImGui::End();
}

}  // namespace landsite::app
