#include "landsite/app/CellSummary.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite::app {

namespace {

std::string format(const char* fmt, double value) {
    char text[64];
    std::snprintf(text, sizeof text, fmt, value);
    return text;
}

std::string orNa(const std::optional<double>& value, const char* fmt) {
    return value ? format(fmt, *value) : std::string("n/a");
}

}  // namespace

std::string describeCell(const CellResult& cell) {
    std::string line = "cell (" + std::to_string(cell.row) + ", " + std::to_string(cell.col) + "): ";
    const auto plane = [&](double v) { return cell.has_plane ? std::optional<double>(v) : std::nullopt; };
    line += "slope " + orNa(plane(cell.slope_deg), "%.1f\xC2\xB0");
    line += ", neighbour " + orNa(cell.has_plane ? cell.neighbor_deg : std::nullopt, "%.1f\xC2\xB0");
    line += ", kurtosis " + orNa(cell.has_plane ? cell.kurtosis : std::nullopt, "%.2f");
    line += ", roughness " + orNa(plane(cell.roughness_m * 1000.0), "%.1f mm");
    line += ", " + std::to_string(cell.points) + (cell.points == 1 ? " point" : " points");
    line += ", ";
    line += toString(cell.verdict);
    const std::vector<std::string> reasons = reasonNames(cell.reasons);
    if (cell.verdict != Verdict::Safe && !reasons.empty()) {
        line += ":";
        for (std::size_t k = 0; k < reasons.size(); ++k) line += (k ? ", " : " ") + reasons[k];
    }
    return line;
}

SiteColumns siteColumns(const LandingSite& site) {
    char ground[64];
    std::snprintf(ground, sizeof ground, "(%+.2f, %+.2f) m", site.ground.x(), site.ground.y());
    return {ground, format("%.2f m", site.radius_m()), format("%.2f m", site.distance_m), format("%.3f", site.score)};
}

std::string describeSite(const LandingSite& site) {
    const SiteColumns columns = siteColumns(site);
    std::string line = "site " + std::to_string(site.rank) + ": ground " + columns.ground + ", clear radius " +
                       columns.clear_radius;
    if (std::isfinite(site.obstacle_distance_m))
        line += ", obstruction " + format("%.2f m", site.obstacle_distance_m) + " away";
    line += ", " + columns.distance + " away";
    line += ", slope " + format("%.1f\xC2\xB0", site.slope_deg);
    line += ", roughness " + format("%.1f mm", site.roughness_m * 1000.0);
    line += ", score " + columns.score;
    for (std::size_t k = 0; k < site.reasons.size(); ++k) line += (k ? ", " : " (") + site.reasons[k];
    if (!site.reasons.empty()) line += ")";
    return line;
}

std::string windowTitle(const std::string& scene_name, const ViewState& view,
                        const GridAnalysis* analysis) {
    std::string title = "landsite";
    if (!scene_name.empty()) title += " \xE2\x80\x94 " + scene_name;
    if (analysis && view.has_last_selected) {
        const auto [row, col] = view.last_selected;
        if (row >= 0 && row < analysis->rows() && col >= 0 && col < analysis->cols() &&
            static_cast<std::size_t>(analysis->rows()) * analysis->cols() == analysis->cells.size())
            title += " \xE2\x80\x94 " + describeCell(analysis->cell(row, col));
    }
    return title;
}

}  // namespace landsite::app
