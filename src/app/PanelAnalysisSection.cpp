#include "PanelAnalysisSection.h"

#include <imgui.h>

#include "PanelWidgets.h"
#include "landsite/report/Report.h"

namespace landsite::app {

namespace {

void recordItemRect(PanelState& panel, const char* name) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    panel.item_rects[name] = {lo.x, lo.y, hi.x, hi.y};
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

}  // namespace

int fitMethodRow(FitMethod fit) {
    return fit == FitMethod::Disparity ? 0 : fit == FitMethod::Tls ? 1 : 2;
}

FitMethod fitMethodAtRow(int row) {
    return row == 0 ? FitMethod::Disparity : row == 1 ? FitMethod::Tls : FitMethod::Ols;
}

AnalysisOptions defaultsKeepingSetup(const AnalysisOptions& current) {
    AnalysisOptions defaults;
    defaults.up = current.up;
    defaults.threads = current.threads;
    return defaults;
}

void drawAnalysisSection(ViewerSession& session, PanelState& panel) {
    if (!ImGui::CollapsingHeader("Analysis", ImGuiTreeNodeFlags_DefaultOpen)) return;
    AnalysisOptions& o = panel.editing;
    bool changed = false;

    int grid[2] = {o.rows, o.cols};
    rowLabel("Grid rows x cols");
    // Logarithmic: 10 to 60 a side is where most of a 1000-cell span is used.
    if (ImGui::SliderInt2("##grid", grid, static_cast<int>(kGridSideSpan.lo), static_cast<int>(kGridSideSpan.hi), "%d",
                          ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
        o.rows = grid[0];
        o.cols = grid[1];
        changed = true;
    }
    helpMarker("The image is divided into rows x columns cells; a plane is fitted to each. "
               "Ctrl+click a slider to type a value.");

    int fit = fitMethodRow(o.fit);
    rowLabel("Plane fit");
    if (ImGui::Combo("##fit", &fit, "disparity (noise-weighted)\0total least squares\0ordinary (thesis eq. 16)\0")) {
        o.fit = fitMethodAtRow(fit);
        changed = true;
    }

    rowLabel("Max slope");
    changed |= ImGui::SliderScalar("##slope", ImGuiDataType_Double, &o.max_slope_deg, &kMaxSlopeSpan.lo,
                                   &kMaxSlopeSpan.hi, "%.1f\xC2\xB0", ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A safe cell's plane is at most this steep (the thesis used 25\xC2\xB0).");
    rowLabel("Max neighbour");
    changed |= ImGui::SliderScalar("##neighbor", ImGuiDataType_Double, &o.max_neighbor_deg,
                                   &kMaxNeighborSpan.lo, &kMaxNeighborSpan.hi, "%.1f\xC2\xB0", ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Largest mean angle between a cell's plane and its neighbours' (the thesis's "
               "\"average adjacent\", 25\xC2\xB0).");
    rowLabel("Max roughness");
    changed |= ImGui::SliderScalar("##residual", ImGuiDataType_Double, &o.max_residual_m,
                                   &kMaxResidualSpan.lo, &kMaxResidualSpan.hi, "%.3f m",
                                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Largest roughness of a safe cell (--max-residual): how far the cell's 3x3-pixel "
               "means stray from its plane. Bumps taller than this are unsafe.");
    rowLabel("Min points");
    changed |= ImGui::SliderInt("##minpoints", &o.min_points, static_cast<int>(kMinPointsSpan.lo),
                                static_cast<int>(kMinPointsSpan.hi), "%d",
                                ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Cells with fewer points are unknown, never safe.");
    rowLabel("Slope confidence");
    changed |= ImGui::SliderScalar("##confidence", ImGuiDataType_Double, &o.slope_confidence,
                                   &kSlopeConfidenceSpan.lo, &kSlopeConfidenceSpan.hi, "%.1f \xCF\x83",
                                   ImGuiSliderFlags_AlwaysClamp);
    helpMarker("A safe cell needs slope + k\xC2\xB7sigma within the limit: thin data must show the "
               "cell is flat. 0 is the thesis's test.");

    // The vehicle and the vertical: what the landing decision on the elevation map is made for.
    rowLabel("Vehicle radius");
    changed |= ImGui::SliderScalar("##radius", ImGuiDataType_Double, &o.vehicle_radius_m, &kVehicleRadiusSpan.lo,
                                   &kVehicleRadiusSpan.hi, "%.2f m",
                                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    recordItemRect(panel, "vehicle_radius");
    helpMarker("A landing site is a disc of this radius on clear, level ground (--vehicle-radius).");
    rowLabel("Margin");
    changed |= ImGui::SliderScalar("##margin", ImGuiDataType_Double, &o.margin_m, &kMarginSpan.lo, &kMarginSpan.hi,
                                   "%.2f m", ImGuiSliderFlags_AlwaysClamp);
    recordItemRect(panel, "margin");
    helpMarker("No obstruction may stand within the radius plus this margin of a site's centre (--margin).");
    rowLabel("Max obstacle");
    changed |= ImGui::SliderScalar("##obstacle", ImGuiDataType_Double, &o.max_obstacle_m, &kMaxObstacleSpan.lo,
                                   &kMaxObstacleSpan.hi, "%.2f m",
                                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    helpMarker("Anything standing higher than this above the ground is an obstruction (--max-obstacle).");
    changed |= ImGui::Checkbox("Vertical from the ground (--up auto)", &o.up_auto);
    helpMarker("Judge slopes against the ground plane found in the scene instead of the given vertical: "
               "for a camera whose tilt is unknown. On uniformly sloped ground it calls the slope level.");

    if (ImGui::Button("Defaults")) {
        o = defaultsKeepingSetup(o);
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

}  // namespace landsite::app
