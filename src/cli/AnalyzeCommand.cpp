// landsite analyze SCENE: the chapter IV analysis of one data set, as a summary, JSON, CSV and the
// overlay picture of the thesis's Figure 25. landsite analyze --sequence DIR: a descent, each
// frame's sites without and with the memory of the frames before (docs/descent.md).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/analysis/GroundMemory.h"
#include "landsite/capture/ReplayFrameSource.h"
#include "landsite/core/Error.h"
#include "landsite/core/MemoryBudget.h"
#include "landsite/core/Timing.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/OutputSet.h"
#include "landsite/io/PointCloudFile.h"
#include "landsite/io/PosesFile.h"
#include "landsite/io/VerticalFile.h"
#include "landsite/io/DataSet.h"
#include "landsite/report/Overlay.h"
#include "landsite/report/Report.h"
#include "landsite/report/SequenceReport.h"

namespace landsite::cli {
namespace {

namespace fs = std::filesystem;

struct AnalyzeArgs {
    std::string scene;
    std::string sequence, poses;
    AnalysisFlags flags;
    MemoryOptions memory;
    std::string memory_threshold;  // a flag of landsite.sequence/1's memory, refused
    std::string json, csv, overlay, overlay_ppm;
    bool force = false;
    bool quiet = false;
};

// "-" writes to stdout; anything else goes through a temp file and a rename.
void writeText(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return;
    }
    writeFileAtomically(path, text, force);
}

// Every output of one scene as a set: all of them in place, or none (io/OutputSet.h). What goes to
// stdout follows once the files are in place. The report and the CSV are streamed, so that a
// 1000x1000 grid's are never held whole.
void writeSceneOutputs(const AnalyzeArgs& a, const Scene& scene, const GridAnalysis& analysis,
                       const ReportTiming& timing) {
    OutputSet files(a.force);
    const auto toFile = [](const std::string& path) { return !path.empty() && path != "-"; };
    if (toFile(a.json)) writeReportJson(files.open(a.json), scene, analysis, timing, a.scene);
    if (toFile(a.csv)) writeCellsCsv(files.open(a.csv), analysis);
    if (!a.overlay.empty() || !a.overlay_ppm.empty()) {
        const Rgb8Image overlay = makeOverlay(scene, analysis);
        if (!a.overlay.empty()) files.add(a.overlay, overlayPng(overlay, a.overlay));
        if (!a.overlay_ppm.empty()) files.add(a.overlay_ppm, overlayPpm(overlay, a.overlay_ppm));
    }
    files.place();
    if (a.json == "-") writeReportJson(std::cout, scene, analysis, timing, a.scene);
    if (a.csv == "-") writeCellsCsv(std::cout, analysis);
    std::cout.flush();
}

// A request that cannot fit is refused before the work; a large one says what it will take.
void weighMemory(const Scene& scene, const AnalysisOptions& options) {
    const std::size_t bytes = analysisMemoryBytes(scene, options);
    const std::string what = "a " + std::to_string(options.rows) + "x" + std::to_string(options.cols) + " grid on " +
                             std::to_string(scene.points.size()) + " points";
    requireMemory(bytes, what);
    constexpr std::size_t kWorthSaying = std::size_t{256} << 20;
    if (bytes > kWorthSaying) std::fprintf(stderr, "landsite: %s needs about %s of memory\n", what.c_str(), formatBytes(bytes).c_str());
}

// The data sets of a descent, in frame order.
std::vector<fs::path> listSequence(const std::string& dir) {
    requireFolder(dir);
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file() && isSceneFileName(entry.path())) files.push_back(entry.path());
    if (ec) throw InputError(dir + ": cannot list this folder: " + ec.message());
    if (files.empty()) throw InputError(dir + ": no data sets (*.ppm, *.pcd, *.ply) in this folder");
    std::sort(files.begin(), files.end(), [](const fs::path& x, const fs::path& y) {
        // capture names frames "<s>.ppm", "<s>-2.ppm", ..., "<s>-10.ppm": natural order is frame order
        return naturalLess(x.stem().string(), y.stem().string());
    });
    return files;
}

std::vector<LandingSite> bestOf(const std::vector<LandingSite>& sites, int keep) {
    return {sites.begin(), sites.begin() + std::min<std::ptrdiff_t>(keep, static_cast<std::ptrdiff_t>(sites.size()))};
}

void runSequence(const AnalyzeArgs& a) {
    const AnalysisOptions options = a.flags.resolve();
    if (!a.csv.empty() || !a.overlay.empty() || !a.overlay_ppm.empty())
        throw OptionsError("--csv and --overlay are for one scene; with --sequence only --json is written");
    if (!a.memory_threshold.empty())
        throw OptionsError("--memory-threshold is gone: the memory fuses heights now, and a remembered site, like a "
                           "frame's, needs p_safe of at least --confidence");
    {
        const NamedPath inputs[] = {{"--poses", a.poses}};
        const NamedPath outputs[] = {{"--json", a.json}};
        checkOutputsApart(inputs, outputs);
        checkOutputs(outputs, a.force);
    }
    if (options.criteria != Criteria::Landsite)
        throw OptionsError("--sequence needs landsite's criteria: its memory fuses elevation maps, which --criteria "
                           "thesis does not build");
    GroundMemory memory(a.memory);  // checks the memory flags
    const std::vector<fs::path> files = listSequence(a.sequence);
    const std::vector<Eigen::Vector2d> offsets =
        a.poses.empty() ? std::vector<Eigen::Vector2d>(files.size(), Eigen::Vector2d::Zero())
                        : readPoses(a.poses, files.size());

    SequenceSettings settings;
    settings.directory = a.sequence;
    settings.poses = a.poses;
    settings.analysis = options;
    settings.memory = a.memory;
    const bool print = !a.quiet && a.json != "-";

    std::vector<SequenceFrame> frames;
    GridAnalysis analysis;
    for (std::size_t k = 0; k < files.size(); ++k) {
        const Scene scene = readScene(files[k], {options.up.x(), options.up.y(), options.up.z()});
        if (k == 0) weighMemory(scene, options);  // a descent's frames are alike
        analyzeScene(scene, a.flags.forDataSet(options, files[k].string()), analysis);
        memory.add(analysis.elevation, offsets[k]);
        SequenceFrame frame;
        frame.file = files[k].filename().string();
        frame.offset = offsets[k];
        frame.ground = analysis.ground;
        frame.sites_without = bestOf(analysis.sites, settings.sites_per_frame);
        frame.sites_with = bestOf(rememberedSites(memory, analysis, offsets[k]), settings.sites_per_frame);
        frames.push_back(std::move(frame));
        if (print) {
            const std::string line = formatSequenceFrame(frames, k);
            std::fwrite(line.data(), 1, line.size(), stdout);
            std::fflush(stdout);
        }
    }
    if (!a.json.empty()) writeText(a.json, formatJson(makeSequenceReport(frames, settings)), a.force);
    if (print) {
        const std::string summary = formatSequenceSummary(frames, settings);
        std::fwrite(summary.data(), 1, summary.size(), stdout);
    }
}

void runAnalyze(const AnalyzeArgs& a) {
    if (!a.sequence.empty()) {
        if (!a.scene.empty()) throw OptionsError("give a scene or --sequence DIR, not both");
        runSequence(a);
        return;
    }
    if (a.scene.empty()) throw OptionsError("analyze needs a scene (a .ppm data set) or --sequence DIR");
    if (!a.poses.empty()) throw OptionsError("--poses needs --sequence DIR");
    const AnalysisOptions options = a.flags.resolve();  // bad flags fail before any work
    const std::string sidecar = a.flags.upFromSidecar() ? verticalFileFor(a.scene).string() : std::string();
    const NamedPath inputs[] = {{"scene", a.scene}, {"--up sidecar", sidecar}};
    const NamedPath outputs[] = {{"--json", a.json}, {"--csv", a.csv}, {"--overlay", a.overlay},
                                 {"--overlay-ppm", a.overlay_ppm}};
    checkOutputsApart(inputs, outputs);
    checkOutputs(outputs, a.force);  // a missing folder or a taken name fails before the analysis
    const AnalysisOptions scene_options = a.flags.forDataSet(options, a.scene);  // a bad sidecar fails first too

    auto start = std::chrono::steady_clock::now();
    const Eigen::Vector3d& up = scene_options.up;  // an unorganised cloud is seen down it
    const Scene scene = readScene(a.scene, {up.x(), up.y(), up.z()});
    ReportTiming timing;
    timing.load_ms = millisecondsSince(start);
    weighMemory(scene, scene_options);

    start = std::chrono::steady_clock::now();
    const GridAnalysis analysis = analyzeScene(scene, scene_options);
    timing.analyze_ms = millisecondsSince(start);

    writeSceneOutputs(a, scene, analysis, timing);
    // Keep stdout machine-readable when a report goes there.
    if (!a.quiet && a.json != "-" && a.csv != "-") {
        const std::string summary = formatSummary(scene, analysis, timing, a.scene);
        std::fwrite(summary.data(), 1, summary.size(), stdout);
    }
}

}  // namespace

void addAnalyzeCommand(CLI::App& app) {
    auto args = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand("analyze", "judge every grid cell of a data set and rank landing sites");
    cmd->add_option("scene", args->scene, "data set (.ppm with embedded points) or point cloud (PCD, PLY)");
    cmd->add_option("--sequence", args->sequence,
                    "a descent: every data set in this folder, in file-name order, without and with the memory");
    cmd->add_option("--poses", args->poses,
                    "with --sequence: one 'u v' line per frame, its ground origin in the first frame's ground "
                    "coordinates (m); default: straight down, all zero");
    cmd->add_option("--memory-decay", args->memory.decay, "with --sequence: weight of the memory against a new frame")
        ->capture_default_str();
    // Gone with landsite.sequence/1's beliefs; refused with a reason rather than as unknown.
    cmd->add_option("--memory-threshold", args->memory_threshold)->group("");
    addAnalysisFlags(cmd, args->flags);
    cmd->add_option("--json", args->json,
                    "write the landsite.report/2 JSON here, landsite.sequence/2 with --sequence (- for stdout)");
    cmd->add_option("--csv", args->csv, "write one line per cell here (- for stdout)");
    cmd->add_option("--overlay", args->overlay, "write the image with safe cells boxed and top sites marked (PNG)");
    cmd->add_option("--overlay-ppm", args->overlay_ppm, "the same picture as the thesis's Overlay.ppm");
    cmd->add_flag("--force", args->force, "replace output files that exist");
    cmd->add_flag("-q,--quiet", args->quiet, "no summary on stdout");
    cmd->callback([args] { runAnalyze(*args); });
}

}  // namespace landsite::cli
