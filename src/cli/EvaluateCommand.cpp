// landsite evaluate: how often landsite is right, measured on synthetic scenes with ground truth
// (docs/accuracy.md). Every scene of the suite is analysed twice, with landsite's criteria and the
// thesis's (slope and neighbour angle only), and both are scored against the truth: false safe
// cells, truly clear ground found, false safe landing sites. --table7 instead reproduces the
// thesis's Table 7: the pallet's slope at its six tilts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "StereoFlags.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Error.h"
#include "landsite/evaluation/EvaluationSuite.h"
#include "landsite/evaluation/PalletSlope.h"
#include "landsite/evaluation/SceneScore.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/InputText.h"
#include "landsite/io/OutputSet.h"
#include "landsite/report/Report.h"

namespace landsite::cli {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct EvaluateArgs {
    int seeds = 10;
    std::uint64_t first_seed = 1;
    std::string scenes = "obstacles,pallet,holes,sloped,tilted";
    std::string heights = "2.44,3.2,4.0";
    bool table7 = false;
    std::string truth_surface = "ground";
    int failures = 20;
    std::string json_out;
    std::string only;          // --cases: only the cases whose name holds this
    std::string write_scenes;  // --write-scenes: a folder for each case's data set
    bool force = false;
    bool verbose = false;
    AnalysisFlags analysis;
    StereoFlags stereo;
};

constexpr Criteria kCriteria[] = {Criteria::Landsite, Criteria::Thesis};

constexpr const char* kHeightsFlag = "--heights (heights in metres such as 2.44,3.2,4.0)";

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const std::string_view name = trimmed(item, " ");
        if (!name.empty()) items.emplace_back(name);
    }
    return items;
}

std::vector<SuiteFamily> parseFamilies(const std::string& text) {
    std::vector<SuiteFamily> families;
    for (const std::string& name : splitList(text)) {
        if (name == "all") return allSuiteFamilies();
        families.push_back(parseSuiteFamily(name));
    }
    return families;
}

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

void writeText(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return;
    }
    writeFileAtomically(path, text, force);
}

// The analysis options for one case: the criteria, and the scene's true vertical (an IMU's)
// unless the vertical is to be estimated (--up auto).
// The sim rig's scenes come through a matcher, whose disparity noise the map's model takes unless
// --disparity-noise asks for more.
AnalysisOptions optionsFor(const AnalysisOptions& base, Criteria criteria, const GroundTruth& truth,
                           const SuiteCase& c, const StereoOptions& stereo) {
    AnalysisOptions o = base;
    o.criteria = criteria;
    if (c.family == SuiteFamily::SimRig)
        o.disparity_noise_px = std::max(o.disparity_noise_px, disparityNoisePx(stereo.matcher.kind));
    if (!o.up_auto) o.up = truth.up;
    o.check();
    return o;
}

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
            const GridAnalysis analysis = analyzeScene(cs.scene, optionsFor(base, kCriteria[k], cs.truth, c, stereo));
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

void runSuite(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo) {
    TruthLimits limits = TruthLimits::of(base);
    limits.ground_only = a.truth_surface == "ground";
    limits.check();
    SuiteRun run = scoreSuite(a, base, stereo, limits);
    if (a.json_out != "-") printSuite(a, base, limits, run);
    if (!a.json_out.empty()) writeText(a.json_out, formatJson(suiteJson(a, base, limits, run)), a.force);
}

// Mean and sample standard deviation.
struct Spread {
    double mean = 0, sd = 0;
    int n = 0;
};
Spread spreadOf(const std::vector<double>& v) {
    Spread s;
    s.n = static_cast<int>(v.size());
    if (v.empty()) return s;
    for (double x : v) s.mean += x;
    s.mean /= v.size();
    if (v.size() > 1) {
        for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(s.sd / (v.size() - 1));
    }
    return s;
}

// Right-aligned in `width` characters.
std::string column(const std::string& text, std::size_t width) {
    return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}
std::string column(double value, std::size_t width) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return column(std::string(text), width);
}

std::string spreadText(const Spread& s) {
    if (s.n == 0) return "-";
    char text[48];
    std::snprintf(text, sizeof text, "%.2f +- %.2f", s.mean, s.sd);
    return text;
}

void runTable7(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo) {
    const std::vector<SuiteFamily> families = parseFamilies(a.scenes);
    const bool sim = std::find(families.begin(), families.end(), SuiteFamily::SimRig) != families.end();
    const std::vector<double> heights = parseNumbers(a.heights, kHeightsFlag);
    if (a.seeds < 1) throw OptionsError("--seeds must be at least 1");
    const double height = heights.front();
    json rows = json::array();
    if (a.json_out != "-") {
        std::printf("Table 7: the pallet's slope (degrees); landsite: mean +- sd over seeds %llu-%llu at %.2f m, grid "
                    "%dx%d\n",
                    static_cast<unsigned long long>(a.first_seed),
                    static_cast<unsigned long long>(a.first_seed + a.seeds - 1), height, base.rows, base.cols);
        std::string header = column("truth", 7) + column("thesis", 9) + column("synth selection", 19) +
                             column("synth centre cell", 19);
        if (sim) header += column("sim selection", 19) + column("sim centre cell", 19);
        std::printf("%s\n", header.c_str());
    }
    for (std::size_t t = 0; t < std::size(kTable7Tilts); ++t) {
        std::vector<double> selection, centre, sim_selection, sim_centre;
        for (int s = 0; s < a.seeds; ++s) {
            SuiteCase c;
            c.family = SuiteFamily::Pallet;
            c.spec.scene = SynthSceneKind::Pallet;
            c.spec.seed = a.first_seed + static_cast<std::uint64_t>(s);
            c.spec.tilt_deg = kTable7Tilts[t];
            c.spec.camera_height_m = height;
            for (const SuiteFamily family : {SuiteFamily::Pallet, SuiteFamily::SimRig}) {
                if (family == SuiteFamily::SimRig && !sim) continue;
                c.family = family;
                const CaseScene cs = makeCaseScene(c, stereo);
                const GridAnalysis analysis = analyzeScene(cs.scene, optionsFor(base, Criteria::Landsite, cs.truth, c, stereo));
                const PalletSlope p = measurePalletSlope(cs.truth, analysis);
                auto& sel = family == SuiteFamily::SimRig ? sim_selection : selection;
                auto& mid = family == SuiteFamily::SimRig ? sim_centre : centre;
                if (p.selection_deg) sel.push_back(*p.selection_deg);
                if (p.centre_cell_deg) mid.push_back(*p.centre_cell_deg);
            }
        }
        const Spread sel = spreadOf(selection), mid = spreadOf(centre);
        const Spread ssel = spreadOf(sim_selection), smid = spreadOf(sim_centre);
        if (a.json_out != "-") {
            std::string line = column(kTable7Tilts[t], 7) + column(kTable7ViewerEstimates[t], 9) +
                               column(spreadText(sel), 19) + column(spreadText(mid), 19);
            if (sim) line += column(spreadText(ssel), 19) + column(spreadText(smid), 19);
            std::printf("%s\n", line.c_str());
        }
        json row = {{"truth_deg", kTable7Tilts[t]},
                    {"thesis_viewer_deg", kTable7ViewerEstimates[t]},
                    {"synth_selection", {{"mean_deg", sel.mean}, {"sd_deg", sel.sd}, {"scenes", sel.n}}},
                    {"synth_centre_cell", {{"mean_deg", mid.mean}, {"sd_deg", mid.sd}, {"scenes", mid.n}}}};
        if (sim) {
            row["sim_selection"] = {{"mean_deg", ssel.mean}, {"sd_deg", ssel.sd}, {"scenes", ssel.n}};
            row["sim_centre_cell"] = {{"mean_deg", smid.mean}, {"sd_deg", smid.sd}, {"scenes", smid.n}};
        }
        rows.push_back(row);
    }
    if (!a.json_out.empty()) {
        const json report = {{"format", "landsite.table7/1"},
                             {"seeds", a.seeds},
                             {"first_seed", a.first_seed},
                             {"height_m", height},
                             {"grid", {{"rows", base.rows}, {"cols", base.cols}}},
                             {"rows", rows}};
        writeText(a.json_out, formatJson(report), a.force);
    }
}

void runEvaluate(const EvaluateArgs& a) {
    // Every flag is checked before the first scene is made.
    const AnalysisOptions base = a.analysis.resolve();
    a.analysis.refuseSidecar("evaluate (it gives each scene its true vertical)");
    const StereoOptions stereo = a.stereo.resolve();
    if (stereo.reference != ReferenceView::Right)
        throw OptionsError("--reference: the sim rig's truth is of the right (reference) view; use right");
    if (a.failures < 0) throw OptionsError("--failures must not be negative");
    if (a.truth_surface != "ground" && a.truth_surface != "any")
        throw OptionsError("--truth-surface: expected ground or any, got '" + a.truth_surface + "'");
    parseFamilies(a.scenes);
    parseNumbers(a.heights, kHeightsFlag);
    // Refuse before the suite runs, not after minutes of work.
    {
        const NamedPath outputs[] = {{"--json", a.json_out}};
        checkOutputs(outputs, a.force);
        if (!a.write_scenes.empty()) {
            const NamedPath in_folder[] = {{"--write-scenes", (std::filesystem::path(a.write_scenes) / "case.ppm").string()}};
            checkOutputs(in_folder, true);
        }
    }
    if (a.table7)
        runTable7(a, base, stereo);
    else
        runSuite(a, base, stereo);
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
    auto a = std::make_shared<EvaluateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "evaluate",
        "score landsite on synthetic scenes with ground truth, landsite's criteria beside the thesis's; each "
        "analysis is given the scene's true vertical (--up is ignored) unless --up auto");
    cmd->add_option("--seeds", a->seeds, "seeds per scene family")->capture_default_str();
    cmd->add_option("--first-seed", a->first_seed, "the first seed")->capture_default_str();
    cmd->add_option("--scenes", a->scenes,
                    "scene families: obstacles, pallet, holes, sloped, tilted, sim, wide, overhang, road, or all")
        ->capture_default_str();
    cmd->add_option("--heights", a->heights, "camera heights, metres, cycled by the seed (--table7: the first)")
        ->capture_default_str();
    cmd->add_flag("--table7", a->table7, "the thesis's Table 7 instead: the pallet's slope at its six tilts");
    cmd->add_option("--truth-surface", a->truth_surface,
                    "where a truly clear disc may lie: ground (the ground itself) or any level, flat surface "
                    "(the top of synth's step)")
        ->capture_default_str();
    cmd->add_option("--failures", a->failures, "false safe sites to list per criteria")->capture_default_str();
    cmd->add_option("--json", a->json_out, "write the scores as JSON to this file, or - for stdout (no table then)");
    cmd->add_flag("--force", a->force, "replace the JSON file if it exists");
    cmd->add_flag("-v,--verbose", a->verbose, "one line per scene and criteria on stderr");
    cmd->add_option("--cases", a->only, "only the cases whose name holds this text, e.g. 'sim 0deg h3.20'");
    cmd->add_option("--write-scenes", a->write_scenes,
                    "write each case's data set into this folder as NAME.ppm (spaces as _), to look at with view or analyze")
        ->check(CLI::ExistingDirectory);
    addAnalysisFlags(cmd, a->analysis);
    addStereoFlags(cmd, a->stereo, StereoProfile::SinglePair);
    cmd->callback([a] { runEvaluate(*a); });
}

}  // namespace landsite::cli
