// landsite evaluate: how often landsite is right, measured on synthetic scenes with ground truth
// (docs/accuracy.md). Every scene of the suite is analysed twice, with landsite's criteria and the
// thesis's, and both are scored against the truth: false safe cells, truly clear ground found,
// false safe landing sites (EvaluateSuite.cpp). --table7 instead reproduces the thesis's Table 7:
// the pallet's slope at its six tilts (EvaluateTable7.cpp). Here: the flags, checked before any
// scene is made.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "Commands.h"
#include "EvaluateCommand.h"
#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/InputText.h"
#include "landsite/io/OutputSet.h"

namespace landsite::cli {
namespace {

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

}  // namespace

std::vector<SuiteFamily> parseFamilies(const std::string& text) {
    std::vector<SuiteFamily> families;
    for (const std::string& name : splitList(text)) {
        if (name == "all") return allSuiteFamilies();
        families.push_back(parseSuiteFamily(name));
    }
    return families;
}

void writeText(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return;
    }
    writeFileAtomically(path, text, force);
}

namespace {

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
