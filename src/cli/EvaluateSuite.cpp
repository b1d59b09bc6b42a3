// landsite evaluate: the suite's run, scored with landsite's criteria and the thesis's (slope and
// neighbour angle only) against the truth, and its table and JSON (docs/accuracy.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "EvaluateCommand.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/evaluation/SceneScore.h"
#include "landsite/io/DataSet.h"
#include "landsite/report/Report.h"

namespace landsite::cli {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr Criteria kCriteria[] = {Criteria::Landsite, Criteria::Thesis};

std::string percent(int part, int whole) {
    char text[32];
    if (whole == 0) return "-";
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * part / whole);
    return text;
}

// "(0.52, -1.10) m"
std::string placeText(const Eigen::Vector2d& g) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.2f, %.2f) m", g.x(), g.y());
    return text;
}

// "12 (0.3 %)": a count and its share.
std::string countShare(int part, int whole) { return std::to_string(part) + " (" + percent(part, whole) + ")"; }

json pSafeBinsJson(const ScoreTotals& t) {
    json bins = json::array();
    for (std::size_t b = 0; b < t.p_safe_sites.size(); ++b)
        bins.push_back({{"from", kPSafeBinEdges[b]},
                        {"to", kPSafeBinEdges[b + 1]},
                        {"sites", t.p_safe_sites[b]},
                        {"truly_clear", t.p_safe_clear[b]}});
    return bins;
}

json totalsJson(const ScoreTotals& t) {
    return {{"scenes", t.scenes},
            {"cells", t.cells},
            {"safe_cells", t.safe_cells},
            {"false_safe_cells", t.false_safe_cells},
            {"safe_cells_at_edges", t.safe_cells_at_edges},
            {"false_safe_cell_rate", t.falseSafeCellRate()},
            {"hazardous_cells", t.hazardous_cells},
            {"clear_cells", t.clear_cells},
            {"clear_found", t.clear_found},
            {"clear_found_rate", t.clearFoundRate()},
            {"sites", t.sites},
            {"false_safe_sites", t.false_safe_sites},
            {"false_safe_site_rate", t.falseSafeSiteRate()},
            {"scenes_with_false_safe_site", t.scenes_with_false_safe_site},
            {"scenes_with_site", t.scenes_with_site},
            {"chosen_clear", t.chosen_clear},
            {"chosen_clear_rate", t.chosenClearRate()},
            {"scenes_without_site", t.scenes_without_site},
            {"scenes_with_clear_disc", t.scenes_with_clear_disc},
            {"without_site_but_clear_disc", t.without_site_but_clear_disc},
            {"with_site_but_no_clear_disc", t.with_site_but_no_clear_disc},
            {"p_safe_bins", pSafeBinsJson(t)}};
}

json sceneScoreJson(const SceneScore& s, const GroundTruth& truth) {
    json sites = json::array();
    for (const SiteScore& site : s.sites)
        sites.push_back({{"rank", site.rank},
                         {"ground", {site.ground.x(), site.ground.y()}},
                         {"truly_clear", site.truth.clear()},
                         {"p_safe", site.p_safe},
                         {"in_view", site.truth.in_view},
                         {"relief_m", site.truth.relief_m},
                         {"max_slope_deg", site.truth.max_slope_deg},
                         {"obstacle_height_m", site.truth.obstacle_height_m},
                         {"why_not", site.truth.describe(truth)}});
    json out = {{"safe_cells", s.safe_cells},     {"false_safe_cells", s.false_safe_cells},
                {"safe_cells_at_edges", s.safe_cells_at_edges},
                {"hazardous_cells", s.hazardous_cells}, {"clear_cells", s.clear_cells},
                {"clear_found", s.clear_found},   {"false_safe_sites", s.falseSafeSites()},
                {"sites", sites}};
    if (s.best_clear_disc) {
        const DiscAnalysis& d = *s.best_clear_disc;
        json reasons = json::object();
        for (const auto& [reason, share] : d.reasons) reasons[reason] = share;
        out["best_clear_disc"] = {{"place", {d.place.x(), d.place.y()}},
                                  {"safe_share", d.safe_share},
                                  {"unsafe_share", d.unsafe_share},
                                  {"unknown_share", d.unknown_share},
                                  {"outside_share", d.outside_share},
                                  {"clearance_m", d.clearance_m},
                                  {"obstacle_distance_m", d.obstacle_distance_m},
                                  {"reasons", reasons}};
    }
    return out;
}

// One row of the table.
void printRow(const char* criteria, const std::string& family, const ScoreTotals& t) {
    std::printf("%-9s %-10s %6d %8d %17s %7d %8d %17s %6d %15s %13s %7d %10d %9d\n", criteria, family.c_str(), t.scenes,
                t.safe_cells, countShare(t.false_safe_cells, t.safe_cells).c_str(), t.safe_cells_at_edges, t.clear_cells,
                countShare(t.clear_found, t.clear_cells).c_str(), t.sites,
                countShare(t.false_safe_sites, t.sites).c_str(),
                (std::to_string(t.chosen_clear) + "/" + std::to_string(t.scenes_with_site)).c_str(),
                t.scenes_without_site, t.scenes_with_clear_disc, t.without_site_but_clear_disc);
}

// What a run of the suite gathered, per criteria (kCriteria's order).
struct SuiteRun {
    std::size_t cases = 0;
    std::map<std::string, ScoreTotals> totals[2];  // "all" and per family
    std::vector<std::string> false_safe_lines[2];
    std::vector<std::string> missed_lines[2];      // no site, though a truly clear disc was in view
    json scenes = json::array();
    double seconds = 0;
};

SuiteRun scoreSuite(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo,
                    const TruthLimits& limits) {
    SuiteOptions suite;
    suite.seeds = a.seeds;
    suite.first_seed = a.first_seed;
    suite.families = parseFamilies(a.scenes);
    suite.heights = parseNumbers(a.heights, kHeightsFlag);
    const std::vector<SuiteCase> cases = makeSuite(suite);
    SuiteRun run;
    run.cases = cases.size();
    const auto started = Clock::now();
    for (const SuiteCase& c : cases) {
        if (!a.only.empty() && c.name.find(a.only) == std::string::npos) continue;
        const CaseScene cs = makeCaseScene(c, stereo);
        if (!a.write_scenes.empty()) {
            std::string file = c.name;
            std::replace(file.begin(), file.end(), ' ', '_');
            writeDataSet(cs.scene, std::filesystem::path(a.write_scenes) / (file + ".ppm"), {a.force});
        }
        const SceneJudge judge(cs.scene, cs.truth, limits);
        json entry = {{"name", c.name},
                      {"family", toString(c.family)},
                      {"seed", c.spec.seed},
                      {"height_m", c.spec.camera_height_m},
                      {"points", cs.scene.points.size()},
                      {"clear_disc", !judge.clearDiscs().empty()}};
        for (int k = 0; k < 2; ++k) {
            const GridAnalysis analysis = analyzeScene(cs.scene, caseAnalysisOptions(base, kCriteria[k], cs.truth, c, stereo));
            const SceneScore score = judge.score(analysis);
            run.totals[k]["all"].add(score);
            run.totals[k][toString(c.family)].add(score);
            for (const SiteScore& site : score.sites)
                if (site.falseSafe())
                    run.false_safe_lines[k].push_back(c.name + ", site " + std::to_string(site.rank) + " at " +
                                                      placeText(site.ground) + ": " + site.truth.describe(cs.truth));
            if (score.sites.empty() && score.best_clear_disc)
                run.missed_lines[k].push_back(c.name + ": " + placeText(score.best_clear_disc->place) + " " +
                                              score.best_clear_disc->describe());
            entry["criteria"][toString(kCriteria[k])] = sceneScoreJson(score, cs.truth);
            if (a.verbose)
                std::fprintf(stderr, "%-28s %-8s %6zu points, safe %3d (false %d), clear %3d/%3d, sites %2zu (false %d)%s\n",
                             c.name.c_str(), toString(kCriteria[k]), cs.scene.points.size(), score.safe_cells,
                             score.false_safe_cells, score.clear_found, score.clear_cells, score.sites.size(),
                             score.falseSafeSites(), score.clear_disc_exists ? "" : ", no clear disc in view");
        }
        run.scenes.push_back(entry);
    }
    run.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return run;
}

// Lines 0 to `limit` of `lines`, indented, and how many more there were.
void printList(const std::vector<std::string>& lines, int limit) {
    for (std::size_t i = 0; i < lines.size() && static_cast<int>(i) < limit; ++i) std::printf("  %s\n", lines[i].c_str());
    if (static_cast<int>(lines.size()) > limit)
        std::printf("  ... and %zu more (--failures N lists more)\n", lines.size() - limit);
}

void printSuite(const EvaluateArgs& a, const AnalysisOptions& base, const TruthLimits& limits, SuiteRun& run) {
    std::printf("%zu scenes, seeds %llu-%llu, grid %dx%d, vehicle radius %.2f m, margin %.2f m, max obstacle "
                "%.2f m, max step %.2f m, max slope %.1f deg, clear discs on %s; %.1f s\n\n",
                run.cases, static_cast<unsigned long long>(a.first_seed),
                static_cast<unsigned long long>(a.first_seed + a.seeds - 1), base.rows, base.cols,
                limits.vehicle_radius_m, limits.margin_m, limits.max_obstacle_m, limits.max_step_m,
                limits.max_slope_deg, limits.ground_only ? "the ground" : "any level surface", run.seconds);
    std::printf("%-9s %-10s %6s %8s %17s %7s %8s %17s %6s %15s %13s %7s %10s %9s\n", "criteria", "scenes", "count",
                "safe", "false safe", "at edge", "clear", "clear found", "sites", "false safe", "chosen clear", "no site",
                "clear disc", "missed");
    for (int k = 0; k < 2; ++k) {
        for (const auto& [family, t] : run.totals[k])
            if (family != "all") printRow(toString(kCriteria[k]), family, t);
        printRow(toString(kCriteria[k]), "all", run.totals[k]["all"]);
    }
    for (int k = 0; k < 2; ++k) {
        const char* name = toString(kCriteria[k]);
        if (kCriteria[k] == Criteria::Landsite) {
            // How often a site of each p_safe was truly clear: the probability's own check.
            const ScoreTotals& all = run.totals[k]["all"];
            std::printf("\n%s criteria, sites by p_safe:", name);
            for (std::size_t b = 0; b < all.p_safe_sites.size(); ++b)
                std::printf("%s [%g, %g%s %d (%d truly clear)", b ? ";" : "", kPSafeBinEdges[b], kPSafeBinEdges[b + 1],
                            b + 1 == all.p_safe_sites.size() ? "]" : ")", all.p_safe_sites[b], all.p_safe_clear[b]);
            std::printf("\n");
        }
        const auto& lines = run.false_safe_lines[k];
        std::printf("\n%s criteria: %zu false safe sites%s\n", name, lines.size(), lines.empty() ? "" : ":");
        printList(lines, a.failures);
        if (run.missed_lines[k].empty()) continue;
        std::printf("%s criteria: %zu scenes without a site though a truly clear disc was in view; under the "
                    "disc the analysis judged safest:\n",
                    name, run.missed_lines[k].size());
        printList(run.missed_lines[k], a.failures);
    }
}

json suiteJson(const EvaluateArgs& a, const AnalysisOptions& base, const TruthLimits& limits, SuiteRun& run) {
    json report = {{"format", "landsite.evaluation/1"},
                   {"seeds", a.seeds},
                   {"first_seed", a.first_seed},
                   {"grid", {{"rows", base.rows}, {"cols", base.cols}}},
                   {"limits",
                    {{"truth_surface", a.truth_surface},
                     {"max_slope_deg", limits.max_slope_deg},
                     {"max_step_m", limits.max_step_m},
                     {"vehicle_radius_m", limits.vehicle_radius_m},
                     {"margin_m", limits.margin_m},
                     {"max_obstacle_m", limits.max_obstacle_m}}},
                   {"seconds", run.seconds},
                   {"scenes", run.scenes}};
    for (int k = 0; k < 2; ++k) {
        json& out = report["totals"][toString(kCriteria[k])];
        for (const auto& [family, t] : run.totals[k]) out[family] = totalsJson(t);
    }
    return report;
}

}  // namespace

void runSuite(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo) {
    TruthLimits limits = TruthLimits::of(base);
    limits.ground_only = a.truth_surface == "ground";
    limits.check();
    SuiteRun run = scoreSuite(a, base, stereo, limits);
    if (a.json_out != "-") printSuite(a, base, limits, run);
    if (!a.json_out.empty()) writeText(a.json_out, formatJson(suiteJson(a, base, limits, run)), a.force);
}

}  // namespace landsite::cli
