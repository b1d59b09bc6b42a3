// landsite analyze SCENE: the chapter IV analysis of one data set, as a summary, JSON, CSV and the
// overlay picture of the thesis's Figure 25.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/DataSet.h"
#include "landsite/report/Overlay.h"
#include "landsite/report/Report.h"

namespace landsite::cli {
namespace {

struct AnalyzeArgs {
    std::string scene;
    AnalysisFlags flags;
    std::string json, csv, overlay, overlay_ppm;
    bool force = false;
    bool quiet = false;
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// "-" writes to stdout; anything else goes through a temp file and a rename.
void writeText(const std::string& path, const std::string& text, bool force) {
    if (path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return;
    }
    writeFileAtomically(path, text, force);
}

void runAnalyze(const AnalyzeArgs& a) {
    const AnalysisOptions options = a.flags.resolve();  // bad flags fail before any work

    auto start = std::chrono::steady_clock::now();
    const Scene scene = readDataSet(a.scene);
    ReportTiming timing;
    timing.load_ms = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    const GridAnalysis analysis = analyzeScene(scene, options);
    timing.analyze_ms = millisecondsSince(start);

    if (!a.json.empty()) writeText(a.json, makeReport(scene, analysis, timing, a.scene).dump(2) + "\n", a.force);
    if (!a.csv.empty()) writeText(a.csv, formatCellsCsv(analysis), a.force);
    if (!a.overlay.empty() || !a.overlay_ppm.empty()) {
        const Image overlay = makeOverlay(scene, analysis);
        if (!a.overlay.empty()) writePng(overlay, a.overlay, a.force);
        if (!a.overlay_ppm.empty()) writePpm(overlay, a.overlay_ppm, a.force);
    }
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
    cmd->add_option("scene", args->scene, "data set (.ppm with embedded points)")->required();
    addAnalysisFlags(cmd, args->flags);
    cmd->add_option("--json", args->json, "write the landsite.report/1 JSON here (- for stdout)");
    cmd->add_option("--csv", args->csv, "write one line per cell here (- for stdout)");
    cmd->add_option("--overlay", args->overlay, "write the image with safe cells boxed and top sites marked (PNG)");
    cmd->add_option("--overlay-ppm", args->overlay_ppm, "the same picture as the thesis's Overlay.ppm");
    cmd->add_flag("--force", args->force, "replace output files that exist");
    cmd->add_flag("-q,--quiet", args->quiet, "no summary on stdout");
    cmd->callback([args] { runAnalyze(*args); });
}

}  // namespace landsite::cli
