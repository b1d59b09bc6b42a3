// landsite synth: a synthetic scene with ground truth (docs/synth.md), written as a thesis data
// set plus <out>.truth.json and <out>.labels.pgm beside it.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Commands.h"
#include "landsite/core/Error.h"
#include "AnalysisFlags.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/OutputSet.h"
#include "landsite/report/Report.h"
#include "landsite/synth/GroundTruthFiles.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kLargestThesisScene = 214971;  // Table 2's biggest data set

struct SynthArgs {
    std::string scene = "pallet";
    std::uint64_t seed = 1;
    double height = 2.44;
    double tilt = 15.89;
    double noise = 0.15;
    double ground_tilt = 0.0;
    double camera_pitch = 0.0;
    double baseline = 0.12;
    double focal = 0.0;
    double max_depth = 5.0;
    std::int64_t points = 0;
    bool points_given = false;
    std::string size;
    std::vector<std::string> holes;
    std::string out;
    bool force = false;
};

// "640x480" -> (640, 480).
std::pair<int, int> parseSize(const std::string& text) {
    return parseIntPair(text, "--size", "xX", 1, 20000, "WIDTHxHEIGHT such as 640x480");
}

// "U,V,R" -> a hole at (U * width, V * height) with radius R * width.
HoleRegion parseHole(const std::string& text) {
    const std::vector<double> v =
        parseNumbers(text, "--hole (U,V,R: centre and radius as fractions of the image, such as 0.5,0.5,0.1)", 3);
    return {v[0], v[1], v[2]};
}

SynthSpec specFrom(const SynthArgs& a) {
    SynthSpec spec;
    spec.scene = parseSynthSceneKind(a.scene);
    spec.seed = a.seed;
    spec.camera_height_m = a.height;
    spec.tilt_deg = a.tilt;
    spec.noise_px = a.noise;
    spec.ground_tilt_deg = a.ground_tilt;
    spec.camera_pitch_deg = a.camera_pitch;
    spec.baseline_m = a.baseline;
    spec.focal_px = a.focal;
    spec.max_depth_m = a.max_depth;
    // Asked for, the count is what was asked; left out, the scene's own (large: Table 2's biggest).
    if (a.points_given && a.points < 1)
        throw OptionsError("--points must be at least 1 (leave it out for the scene's own count), got " +
                           std::to_string(a.points));
    spec.points = a.points;
    if (spec.scene == SynthSceneKind::Large && spec.points == 0) spec.points = kLargestThesisScene;
    if (!a.size.empty()) std::tie(spec.width, spec.height) = parseSize(a.size);
    for (const std::string& h : a.holes) spec.holes.push_back(parseHole(h));
    spec.timestamp = static_cast<std::int64_t>(std::time(nullptr));
    spec.check();
    return spec;
}

// The three files of one synthetic data set: the data set itself and the truth beside it, named
// after it without its ".ppm".
constexpr const char* kTruthSuffix = ".truth.json";
constexpr const char* kLabelsSuffix = ".labels.pgm";

// -o FILE: the data set's path, the truth's named after it. Empty for -o FOLDER or no -o: then
// the set is numbered in that folder under the scene's timestamp, as the thesis named its files.
struct OutputPaths {
    fs::path dataset, truth, labels;
};

std::optional<OutputPaths> namedOutputs(const std::string& out) {
    std::error_code ec;
    if (out.empty() || fs::is_directory(out, ec)) return std::nullopt;
    OutputPaths p;
    p.dataset = out;
    fs::path base = p.dataset;
    if (base.extension() == ".ppm") base.replace_extension();
    p.truth = base.string() + kTruthSuffix;
    p.labels = base.string() + kLabelsSuffix;
    return p;
}

void runSynth(const SynthArgs& a) {
    const SynthSpec spec = specFrom(a);  // bad flags fail before any work
    const std::optional<OutputPaths> named = namedOutputs(a.out);
    const fs::path folder = a.out.empty() ? fs::path(".") : named ? fs::path() : fs::path(a.out);
    {
        // Every name (or the folder) is checked before the scene is made, so nothing is made for naught.
        const NamedPath outputs[] = {
            {"-o", named ? named->dataset.string() : (folder / (std::to_string(spec.timestamp) + ".ppm")).string()},
            {"-o", named ? named->truth.string() : std::string()},
            {"-o", named ? named->labels.string() : std::string()}};
        checkOutputs(outputs, a.force || !named);
    }
    const SyntheticScene synthetic = makeScene(spec);

    std::unique_ptr<OutputSet> files =
        named ? std::make_unique<OutputSet>(a.force)
              : std::make_unique<OutputSet>(folder, std::to_string(synthetic.scene.timestamp));
    files->add(named ? named->dataset.string() : ".ppm", formatDataSet(synthetic.scene));
    files->add(named ? named->truth.string() : kTruthSuffix, formatJson(truthToJson(synthetic.truth)));
    files->add(named ? named->labels.string() : kLabelsSuffix, formatLabelPgm(synthetic.truth));
    // All three or none; racing writers into one folder each get a number of their own.
    const std::vector<fs::path> placed = files->place();
    std::printf("%s: %s scene, %zu points, %dx%d, seed %llu\n%s\n%s\n", placed[0].string().c_str(),
                toString(spec.scene), synthetic.scene.points.size(), synthetic.scene.width(),
                synthetic.scene.height(), static_cast<unsigned long long>(spec.seed), placed[1].string().c_str(),
                placed[2].string().c_str());
}

}  // namespace

void addSynthCommand(CLI::App& app) {
    auto args = std::make_shared<SynthArgs>();
    CLI::App* cmd = app.add_subcommand("synth", "make a synthetic scene with ground truth (docs/synth.md)");
    cmd->add_option("--scene", args->scene, "pallet | obstacles | holes | large | overhang | road")
        ->capture_default_str();
    cmd->add_option("--seed", args->seed, "random seed; the same seed gives the same scene")->capture_default_str();
    cmd->add_option("--height", args->height, "camera height above the ground, metres")->capture_default_str();
    cmd->add_option("--tilt", args->tilt, "pallet tilt, degrees")->capture_default_str();
    cmd->add_option("--noise", args->noise, "disparity noise sigma, pixels")->capture_default_str();
    cmd->add_option("--ground-tilt", args->ground_tilt, "tilt of the ground plane, degrees")->capture_default_str();
    cmd->add_option("--camera-pitch", args->camera_pitch,
                    "the camera turned up from straight down, degrees (90: looking ahead)")
        ->capture_default_str();
    cmd->add_option("--baseline", args->baseline, "stereo baseline, metres")->capture_default_str();
    cmd->add_option("--focal", args->focal, "focal length, pixels (0: the Bumblebee2's 493 at 640 wide)")
        ->capture_default_str();
    cmd->add_option("--max-depth", args->max_depth, "depth limit, metres: no point at or beyond it")
        ->capture_default_str();
    CLI::Option* points = cmd->add_option(
        "--points", args->points, "exactly this many points (large: default 214971; the image grows at 4:3 when needed)");
    cmd->add_option("--size", args->size, "image size WIDTHxHEIGHT (default 640x480)");
    cmd->add_option("--hole", args->holes, "a region with no points: U,V,R as fractions of the image (repeatable)");
    cmd->add_option("-o,--out", args->out,
                    "data set to write (.ppm), or a folder; default: <timestamp>.ppm here, as the thesis");
    cmd->add_flag("--force", args->force, "replace files that exist");
    cmd->callback([args, points] {
        args->points_given = points->count() > 0;
        runSynth(*args);
    });
}

}  // namespace landsite::cli
