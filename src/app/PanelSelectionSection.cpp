#include "PanelSelectionSection.h"

#include <cstdio>

#include <imgui.h>

#include "PanelWidgets.h"
#include "PrintfText.h"
#include "landsite/app/CellSummary.h"
#include "landsite/app/Selection.h"

namespace landsite::app {

namespace {

void drawCellTable(const CellResult& cell) {
    if (!ImGui::BeginTable("##cell", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
    const Rgba verdict_color = cell.verdict == Verdict::Safe     ? kSafeColor
                               : cell.verdict == Verdict::Unsafe ? kUnsafeColor
                                                                 : kUnknownColor;
    for (const CellTableRow& row : cellTableRows(cell)) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (row.kind != CellTableRow::Kind::Reason) ImGui::TextColored(kMutedText, "%s", row.name.c_str());
        ImGui::TableNextColumn();
        switch (row.kind) {
            case CellTableRow::Kind::Figure: ImGui::TextUnformatted(row.value.c_str()); break;
            case CellTableRow::Kind::Verdict: ImGui::TextColored(toImVec4(verdict_color), "%s", row.value.c_str()); break;
            case CellTableRow::Kind::Missing:
            case CellTableRow::Kind::Reason: ImGui::TextColored(kMutedText, "%s", row.value.c_str()); break;
        }
    }
    ImGui::EndTable();
}

void drawSiteTable(ViewState& view, const GridAnalysis& analysis) {
    if (ImGui::BeginTable("##sites", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("#");
        ImGui::TableSetupColumn("Ground (u, v)");
        ImGui::TableSetupColumn("Clear r");
        ImGui::TableSetupColumn("Away");
        ImGui::TableSetupColumn("Score");
        ImGui::TableHeadersRow();
        for (const LandingSite& site : analysis.sites) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            char label[32];
            std::snprintf(label, sizeof label, "%d##site", site.rank);
            ImGui::PushID(site.rank);
            const bool chosen = view.has_last_selected && view.last_selected == CellId{site.row, site.col};
            // Clicking a site selects the cell under its centre as a click on the view
            // would, but never deselects it: the row is a way to find the place, not a toggle.
            if (ImGui::Selectable(label, chosen, ImGuiSelectableFlags_SpanAllColumns))
                showSiteCell(view, CellId{site.row, site.col});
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
}

}  // namespace

std::vector<CellTableRow> cellTableRows(const CellResult& cell) {
    using Kind = CellTableRow::Kind;
    std::vector<CellTableRow> rows;
    const auto missing = [&rows](const char* name) { rows.push_back({Kind::Missing, name, "n/a"}); };
    if (cell.has_plane) {
        rows.push_back({Kind::Figure, "Slope", printfText("%.2f\xC2\xB0  \xC2\xB1 %.2f\xC2\xB0", cell.slope_deg, cell.slope_sigma_deg)});
        if (cell.neighbor_deg) rows.push_back({Kind::Figure, "Neighbour angle", printfText("%.2f\xC2\xB0", *cell.neighbor_deg)});
        else missing("Neighbour angle");
        if (cell.kurtosis) rows.push_back({Kind::Figure, "Kurtosis", printfText("%.2f", *cell.kurtosis)});
        else missing("Kurtosis");
        rows.push_back({Kind::Figure, "Roughness", printfText("%.1f mm", cell.roughness_m * 1000.0)});
        rows.push_back({Kind::Figure, "RMS residual", printfText("%.1f mm", cell.rms_m * 1000.0)});
        rows.push_back({Kind::Figure, "Max residual", printfText("%.1f mm", cell.max_residual_m * 1000.0)});
        rows.push_back({Kind::Figure, "Size", printfText("%.2f x %.2f m", cell.size_m.x(), cell.size_m.y())});
        rows.push_back({Kind::Figure, "Centre", printfText("%.2f, %.2f, %.2f m", cell.centroid.x(), cell.centroid.y(), cell.centroid.z())});
    } else {
        missing("Slope");
    }
    rows.push_back({Kind::Figure, "Points", printfText("%d", cell.points)});
    rows.push_back({Kind::Verdict, "Verdict", toString(cell.verdict)});
    for (const std::string& reason : reasonNames(cell.reasons)) rows.push_back({Kind::Reason, "", reason});
    return rows;
}

std::string selectionCountLabel(std::size_t count) {
    return printfText("%zu cell%s selected", count, count == 1 ? "" : "s");
}

std::string cellHeading(CellId cell, bool selected) {
    return printfText("Cell (%d, %d)%s", cell.first, cell.second, selected ? "" : "  (deselected)");
}

void showSiteCell(ViewState& view, CellId cell) {
    if (view.selection.count(cell)) {
        view.has_last_selected = true;
        view.last_selected = cell;
    } else {
        clickCell(view, cell);
    }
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
    ImGui::TextColored(kMutedText, "%s", selectionCountLabel(view.selection.size()).c_str());

    if (analysis && view.has_last_selected) {
        const auto [r, c] = view.last_selected;
        if (r < analysis->rows() && c < analysis->cols()) {
            ImGui::TextColored(kAccent, "%s", cellHeading(view.last_selected, view.selection.count(view.last_selected)).c_str());
            drawCellTable(analysis->cell(r, c));
        }
    } else {
        ImGui::TextColored(kMutedText, "Click a cell to see its figures.");
    }

    if (analysis && !analysis->sites.empty() && ImGui::TreeNode("Landing sites")) {
        drawSiteTable(view, *analysis);
        ImGui::TreePop();
    }
}

}  // namespace landsite::app
