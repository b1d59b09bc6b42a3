// landsite synth: a synthetic scene with ground truth (docs/synth.md), written as a thesis data
// set plus <out>.truth.json and <out>.labels.pgm beside it.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "Commands.h"
#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/DataSet.h"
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
    std::string size;
    std::vector<std::string> holes;
    std::string out;
    bool force = false;
};

// "640x480" -> (640, 480).
std::pair<int, int> parseSize(const std::string& text) {
    static const std::regex pattern(R"(\s*(\d{1,6})\s*[xX]\s*(\d{1,6})\s*)");
    std::smatch m;
    if (!std::regex_match(text, m, pattern) || std::stoi(m[1]) < 1 || std::stoi(m[2]) < 1)
        throw OptionsError("--size '" + text + "' must be WIDTHxHEIGHT, e.g. 640x480");
    return {std::stoi(m[1]), std::stoi(m[2])};
}

// "U,V,R" -> a hole at (U * width, V * height) with radius R * width.
HoleRegion parseHole(const std::string& text) {
    static const std::regex number(R"(\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*)");
    std::vector<double> v;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        std::smatch m;
        if (!std::regex_match(part, m, number))
            throw OptionsError("--hole '" + text + "' must be U,V,R: centre and radius as fractions of the image");
        v.push_back(std::stod(m[1]));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (v.size() != 3) throw OptionsError("--hole '" + text + "' must be U,V,R: three numbers");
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
struct OutputPaths {
    fs::path dataset, truth, labels;
};

OutputPaths outputPaths(const std::string& out, const Scene& scene) {
    OutputPaths p;
    if (out.empty()) {
        p.dataset = timestampedPath(scene, ".");
    } else if (fs::is_directory(out)) {
        p.dataset = timestampedPath(scene, out);
    } else {
        p.dataset = out;
    }
    fs::path base = p.dataset;
    if (base.extension() == ".ppm") base.replace_extension();
    p.truth = base.string() + ".truth.json";
    p.labels = base.string() + ".labels.pgm";
    return p;
}

void runSynth(const SynthArgs& a) {
    const SynthSpec spec = specFrom(a);  // bad flags fail before any work
    const SyntheticScene synthetic = makeScene(spec);
    const OutputPaths paths = outputPaths(a.out, synthetic.scene);
    if (!a.force) {
        // Refuse before writing anything, so that a set is never half replaced.
        for (const fs::path& p : {paths.dataset, paths.truth, paths.labels})
            if (fs::exists(p)) throw InputError(p.string() + " exists; use --force to replace it");
    }
    writeDataSet(synthetic.scene, paths.dataset, WriteOptions{a.force});
    writeFileAtomically(paths.truth, formatJson(truthToJson(synthetic.truth)), a.force);
    writeFileAtomically(paths.labels, formatLabelPgm(synthetic.truth), a.force);
    std::printf("%s: %s scene, %zu points, %dx%d, seed %llu\n%s\n%s\n", paths.dataset.string().c_str(),
                toString(spec.scene), synthetic.scene.points.size(), synthetic.scene.width(),
                synthetic.scene.height(), static_cast<unsigned long long>(spec.seed),
                paths.truth.string().c_str(), paths.labels.string().c_str());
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
    cmd->add_option("--points", args->points,
                    "exactly this many points (large: default 214971; the image grows at 4:3 when needed)");
    cmd->add_option("--size", args->size, "image size WIDTHxHEIGHT (default 640x480)");
    cmd->add_option("--hole", args->holes, "a region with no points: U,V,R as fractions of the image (repeatable)");
    cmd->add_option("-o,--out", args->out,
                    "data set to write (.ppm), or a folder; default: <timestamp>.ppm here, as the thesis");
    cmd->add_flag("--force", args->force, "replace files that exist");
    cmd->callback([args] { runSynth(*args); });
}

}  // namespace landsite::cli
