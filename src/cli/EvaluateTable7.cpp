// landsite evaluate --table7: the thesis's Table 7 again, the pallet's slope at its six tilts,
// landsite's readings beside the thesis's viewer's (docs/accuracy.md).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "EvaluateCommand.h"
#include "landsite/evaluation/Table7.h"
#include "landsite/report/Report.h"

namespace landsite::cli {
namespace {

using nlohmann::json;

// Right-aligned in `width` characters.
std::string column(const std::string& text, std::size_t width) {
    return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}
std::string column(double value, std::size_t width) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return column(std::string(text), width);
}

std::string spreadText(const SlopeSpread& s) {
    if (s.n == 0) return "-";
    char text[48];
    std::snprintf(text, sizeof text, "%.2f +- %.2f", s.mean, s.sd);
    return text;
}

json spreadJson(const SlopeSpread& s) { return {{"mean_deg", s.mean}, {"sd_deg", s.sd}, {"scenes", s.n}}; }

void printHeader(const Table7Options& t7, const AnalysisOptions& base) {
    std::printf("Table 7: the pallet's slope (degrees); landsite: mean +- sd over seeds %llu-%llu at %.2f m, grid "
                "%dx%d\n",
                static_cast<unsigned long long>(t7.first_seed),
                static_cast<unsigned long long>(t7.first_seed + t7.seeds - 1), t7.height_m, base.rows, base.cols);
    std::string header =
        column("truth", 7) + column("thesis", 9) + column("synth selection", 19) + column("synth centre cell", 19);
    if (t7.with_sim) header += column("sim selection", 19) + column("sim centre cell", 19);
    std::printf("%s\n", header.c_str());
}

void printRow(const Table7Options& t7, const Table7Row& r) {
    std::string line = column(r.truth_deg, 7) + column(r.thesis_viewer_deg, 9) +
                       column(spreadText(r.synth_selection), 19) + column(spreadText(r.synth_centre_cell), 19);
    if (t7.with_sim) line += column(spreadText(r.sim_selection), 19) + column(spreadText(r.sim_centre_cell), 19);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

json table7Json(const Table7Options& t7, const AnalysisOptions& base, const std::vector<Table7Row>& rows) {
    json out = json::array();
    for (const Table7Row& r : rows) {
        json row = {{"truth_deg", r.truth_deg},
                    {"thesis_viewer_deg", r.thesis_viewer_deg},
                    {"synth_selection", spreadJson(r.synth_selection)},
                    {"synth_centre_cell", spreadJson(r.synth_centre_cell)}};
        if (t7.with_sim) {
            row["sim_selection"] = spreadJson(r.sim_selection);
            row["sim_centre_cell"] = spreadJson(r.sim_centre_cell);
        }
        out.push_back(row);
    }
    return {{"format", "landsite.table7/1"},
            {"seeds", t7.seeds},
            {"first_seed", t7.first_seed},
            {"height_m", t7.height_m},
            {"grid", {{"rows", base.rows}, {"cols", base.cols}}},
            {"rows", out}};
}

}  // namespace

void runTable7(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo) {
    const std::vector<SuiteFamily> families = parseFamilies(a.scenes);
    Table7Options t7;
    t7.seeds = a.seeds;
    t7.first_seed = a.first_seed;
    t7.height_m = parseNumbers(a.heights, kHeightsFlag).front();
    t7.with_sim = std::find(families.begin(), families.end(), SuiteFamily::SimRig) != families.end();
    t7.check();
    const bool table = a.json_out != "-";
    if (table) printHeader(t7, base);
    const std::vector<Table7Row> rows = measureTable7(t7, base, stereo, [&](const Table7Row& r) {
        if (table) printRow(t7, r);
    });
    if (!a.json_out.empty()) writeText(a.json_out, formatJson(table7Json(t7, base, rows)), a.force);
}

}  // namespace landsite::cli
