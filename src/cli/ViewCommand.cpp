// landsite view [SCENE]: the point cloud viewer of the thesis's chapter V, in a window.
#include <cstdio>
#include <memory>
#include <string>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "StereoFlags.h"
#include "landsite/app/Viewer.h"
#include "landsite/capture/FrameSources.h"
#include "landsite/core/Error.h"
#include "landsite/render/Shaders.h"

namespace landsite::cli {
namespace {

struct ViewArgs {
    std::string scene;
    AnalysisFlags flags;
    std::string size = "1400x860";
    std::string output_dir = ".";
    std::string report_state;
    int exit_after_frames = 0;
    bool no_vsync = false;
    std::string source, calib;
    bool loop = false;
    StereoFlags stereo;
    int max_points = -1;  // -1: not given (every point, or a budget on a software GL driver)
};

// "1400x860" -> (1400, 860); the range is ViewerOptions::check's.
std::pair<int, int> parseSize(const std::string& text) {
    // The range is ViewerOptions::check's to judge; here only what fits an int.
    return parseIntPair(text, "--size", "xX", -2147483647LL - 1, 2147483647LL, "WIDTHxHEIGHT such as 1400x860");
}

void runView(const ViewArgs& a) {
    app::ViewerOptions options;
    options.scene = a.scene;
    options.analysis = a.flags.resolve();
    a.flags.refuseSidecar("view");
    std::tie(options.width, options.height) = parseSize(a.size);
    options.output_dir = a.output_dir;
    options.report_state = a.report_state;
    options.exit_after_frames = a.exit_after_frames;
    options.vsync = !a.no_vsync;
    if (a.max_points != -1) options.max_points = a.max_points;
    if (!a.source.empty()) {
        // Checked here, before the window opens; whether the source opens is the viewer's to say.
        app::CaptureSetup capture;
        capture.source = a.source;
        parseSourceSpec(a.source);
        capture.stereo = a.stereo.resolve();
        options.analysis = a.flags.resolveFor(capture.stereo.matcher.kind);
        capture.calibration = a.calib;
        capture.source_options.sim.repeat = true;  // the sim rig keeps giving frames, as a camera does
        capture.source_options.loop = a.loop;
        options.capture = capture;
    } else if (!a.calib.empty()) {
        throw OptionsError("--calib needs --source");
    }
    options.shader_dir = shaderDirOverride();
    app::runViewer(options);
}

}  // namespace

void addViewCommand(CLI::App& app) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand(
        "view", "open the viewer window: the image and cloud coloured by the analysis (needs a display)");
    cmd->add_option("scene", args->scene, "data set to open (.ppm with embedded points); more can be opened in the window");
    addAnalysisFlags(cmd, args->flags);
    cmd->add_option("--size", args->size, "window size as WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--output-dir", args->output_dir, "where screenshots (F12) and saved data sets (O) go")
        ->capture_default_str();
    cmd->add_option("--report-state", args->report_state,
                    "on exit, write the view state and selection as JSON here (a new file)");
    cmd->add_option("--exit-after-frames", args->exit_after_frames,
                    "close after this many frames once the scene has loaded (for scripts and tests)");
    cmd->add_flag("--no-vsync", args->no_vsync, "draw without waiting for the display's refresh");
    cmd->add_option("--source", args->source,
                    "capture source for C (one frame) and L (live): sim, usb[:VID:PID], v4l2:/dev/videoN or replay:DIR");
    cmd->add_option("--calib", args->calib, "calibration for the source's pairs (sim and folders with a calib file "
                                            "bring their own)");
    cmd->add_flag("--loop", args->loop, "replay source: start again after the last item");
    addStereoFlags(cmd, args->stereo, StereoProfile::Stream);
    cmd->add_option("--max-points", args->max_points,
                    "draw at most N points in the 3D view (0: all; default all, 150000 on a software GL driver)");
    cmd->callback([args] { runView(*args); });
}

}  // namespace landsite::cli
