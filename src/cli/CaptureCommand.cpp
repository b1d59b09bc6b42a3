// landsite capture --source ...: frames from a camera, the simulated rig or a folder, each turned
// into a scene, analysed and (with -o) saved under its timestamp, with the time of every stage.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "StereoFlags.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/capture/FrameSources.h"
#include "landsite/capture/FrameToScene.h"
#include "landsite/core/Error.h"
#include "landsite/core/Timing.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/OutputSet.h"

namespace landsite::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct CaptureArgs {
    std::string source = "sim";
    std::string calib;
    std::string output;
    int frames = 0;
    StereoFlags stereo;
    AnalysisFlags analysis;
    // Cameras.
    std::string layout = "sbs", bayer = "none", size;
    bool swap_views = false;
    double fps = 0;
    bool loop = false;
    // The simulated rig.
    std::string descent, sim_size = "640x480";
    double sim_height = 2.44;
    SimRigOptions sim;
    bool no_clutter = false;
    bool quiet = false;
};

// "1280x720": a camera frame's WIDTHxHEIGHT (the grid's parser once took it, limited to 1000 a side).
std::pair<int, int> parseFrameSize(const std::string& text, const std::string& flag) {
    return parseIntPair(text, flag, "xX", 1, 16384, "WIDTHxHEIGHT such as 1280x720");
}

FrameSourceOptions sourceOptions(const CaptureArgs& a) {
    FrameSourceOptions o;
    o.format.layout = parseFrameLayout(a.layout);
    o.format.bayer = parseBayerPattern(a.bayer);
    o.format.swap_views = a.swap_views;
    if (!a.size.empty()) {
        const auto [w, h] = parseFrameSize(a.size, "--size");
        o.usb.width = o.v4l2.width = w;
        o.usb.height = o.v4l2.height = h;
    }
    o.usb.fps = static_cast<int>(a.fps);
    o.v4l2.fps = a.fps;
    o.loop = a.loop;
    o.sim = a.sim;
    std::tie(o.sim.width, o.sim.height) = parseFrameSize(a.sim_size, "--sim-size");
    o.sim.heights = a.descent.empty() ? std::vector<double>{a.sim_height}
                                      : parseNumbers(a.descent, "--descent (heights in metres such as 2.44,2.11,1.42)");
    o.sim.clutter = !a.no_clutter;
    // More frames than heights: go round the heights again, with fresh sensor noise.
    o.sim.repeat = a.frames > static_cast<int>(o.sim.heights.size());
    o.sim.check();
    return o;
}

void runCapture(const CaptureArgs& a) {
    // Every flag is checked before a camera is touched.
    const SourceSpec spec = parseSourceSpec(a.source);
    const StereoOptions stereo_options = a.stereo.resolve();
    const AnalysisOptions analysis_options = a.analysis.resolveFor(stereo_options.matcher.kind);
    a.analysis.refuseSidecar("capture");
    if (a.frames < 0) throw OptionsError("--frames must be 0 (until the source ends) or more");
    const FrameSourceOptions options = sourceOptions(a);
    {
        // Scenes saved into the folder being replayed would be played again (for ever, looped).
        const NamedPath inputs[] = {{"--calib", a.calib},
                                    {"replay folder", spec.kind == SourceKind::Replay ? spec.argument : std::string()}};
        const NamedPath outputs[] = {{"-o", a.output}};
        checkOutputsApart(inputs, outputs);
    }
    if (!a.output.empty()) {
        std::error_code ec;
        fs::create_directories(a.output, ec);
        if (!fs::is_directory(a.output)) throw InputError(a.output + ": cannot make this folder");
        const NamedPath in_folder[] = {{"-o", (fs::path(a.output) / "frame.ppm").string()}};
        checkOutputs(in_folder, true);  // a folder that cannot be written fails before the camera starts
    }

    std::unique_ptr<FrameSource> source = openFrameSource(spec, options);
    if (!a.quiet) std::printf("source: %s\n", source->describe().c_str());
    for (const std::string& warning : source->warnings()) std::fprintf(stderr, "landsite: warning: %s\n", warning.c_str());
    FrameToScene to_scene(stereo_options, a.calib);
    int done = 0, skipped = 0;
    const auto started = Clock::now();
    for (int k = 0; a.frames == 0 || k < a.frames; ++k) {
        auto t = Clock::now();
        std::optional<StereoFrame> frame;
        try {
            frame = source->next();
        } catch (const DeviceError& e) {
            throw DeviceError("capture stopped after " + std::to_string(done) + " frames: " + e.what());
        } catch (const InputError& e) {
            std::fprintf(stderr, "landsite: skipping a frame: %s\n", e.what());
            ++skipped;
            continue;
        }
        if (!frame) break;
        const double capture_ms = millisecondsSince(t);

        Scene scene;
        StereoTimes times;
        try {
            FrameToScene::Result r = to_scene.convert(*frame, *source);
            scene = std::move(r.scene);
            times = r.times;
        } catch (const InputError& e) {
            std::fprintf(stderr, "landsite: skipping %s: %s\n", frame->name.c_str(), e.what());
            ++skipped;
            continue;
        }
        t = Clock::now();
        const GridAnalysis analysis = analyzeScene(scene, analysis_options);
        const double analyse_ms = millisecondsSince(t);

        std::string saved;
        if (!a.output.empty()) {
            saved = writeDataSetNumbered(scene, a.output).string();
        }
        ++done;
        if (!a.quiet) {
            std::printf("%s: %zu points; safe %d, unsafe %d, unknown %d; capture %.1f, rectify %.1f, match %.1f, "
                        "reproject %.1f, analyse %.1f ms%s%s\n",
                        frame->name.c_str(), scene.points.size(), analysis.count(Verdict::Safe),
                        analysis.count(Verdict::Unsafe), analysis.count(Verdict::Unknown), capture_ms, times.rectify_ms,
                        times.match_ms, times.reproject_ms, analyse_ms, saved.empty() ? "" : " -> ", saved.c_str());
            std::fflush(stdout);
        }
    }
    const double seconds = millisecondsSince(started) / 1000.0;
    if (!a.quiet)
        std::printf("%d frames in %.2f s (%.1f per second)%s\n", done, seconds, seconds > 0 ? done / seconds : 0.0,
                    skipped ? (", " + std::to_string(skipped) + " skipped").c_str() : "");
    if (done == 0 && skipped > 0) throw InputError("no frame could be processed");
}

}  // namespace

void addCaptureCommand(CLI::App& app) {
    auto a = std::make_shared<CaptureArgs>();
    CLI::App* cmd = app.add_subcommand("capture", "stereo frames from a camera, the sim rig or a folder: scenes, analysed");
    cmd->add_option("--source", a->source, "sim, usb[:VID:PID], v4l2:/dev/videoN or replay:DIR")->capture_default_str();
    cmd->add_option("--calib", a->calib, "calibration (YAML/XML, Middlebury or KIT calib.txt); sim and folders with "
                                         "a calib file bring their own");
    cmd->add_option("-o,--output", a->output, "folder for the scenes, named by timestamp (never overwritten)");
    cmd->add_option("--frames", a->frames, "frames to take; 0: until the source ends")->capture_default_str();
    addStereoFlags(cmd, a->stereo, StereoProfile::Stream);
    addAnalysisFlags(cmd, a->analysis);
    cmd->add_option("--layout", a->layout, "camera frame layout: sbs, tb or interleaved16 (the Bumblebee's)")
        ->capture_default_str();
    cmd->add_option("--bayer", a->bayer, "raw sensor pattern: none, rggb, bggr, grbg, gbrg")->capture_default_str();
    cmd->add_flag("--swap-views", a->swap_views, "the camera's views are the other way round");
    cmd->add_option("--size", a->size, "camera frame size, WIDTHxHEIGHT of the whole frame");
    cmd->add_option("--fps", a->fps, "camera frame rate");
    cmd->add_flag("--loop", a->loop, "replay: start again after the last item");
    cmd->add_option("--descent", a->descent, "sim: one frame per height, metres (the thesis's: 2.44,2.11,1.42)");
    cmd->add_option("--sim-height", a->sim_height, "sim: camera height above the ground, metres")->capture_default_str();
    cmd->add_option("--tilt", a->sim.tilt_deg, "sim: the pallet's tilt, degrees")->capture_default_str();
    cmd->add_option("--baseline", a->sim.baseline_m, "sim: stereo baseline, metres")->capture_default_str();
    cmd->add_option("--focal", a->sim.focal_px, "sim: focal length, pixels; 0: the Bumblebee2's")->capture_default_str();
    cmd->add_option("--sim-size", a->sim_size, "sim: image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--seed", a->sim.seed, "sim: scene and noise seed")->capture_default_str();
    cmd->add_option("--sensor-noise", a->sim.sensor_noise, "sim: camera noise, grey levels")->capture_default_str();
    cmd->add_flag("--no-clutter", a->no_clutter, "sim: only the ground and the pallet");
    cmd->add_flag("-q,--quiet", a->quiet, "no per-frame lines");
    cmd->callback([a] { runCapture(*a); });
}

}  // namespace landsite::cli
