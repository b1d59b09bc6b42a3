// landsite render SCENE -o OUT.png: the viewer's picture without a display (EGL offscreen), for
// reports, scripts and tests; --bench times the frames.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Error.h"
#include "landsite/core/Timing.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/ImageCodec.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/OutputSet.h"
#include "landsite/io/PointCloudFile.h"
#include "landsite/headless/OffscreenContext.h"
#include "landsite/io/DataSet.h"
#include "landsite/render/Camera.h"
#include "landsite/render/ImageView.h"
#include "landsite/render/Renderer.h"
#include "landsite/render/Shaders.h"

namespace landsite::cli {
namespace {

struct RenderArgs {
    std::string scene;
    std::string output;
    AnalysisFlags flags;
    std::string view = "2d";
    std::string color = "threshold";
    std::string size;  // empty: the image's size
    std::string camera;
    float zoom = 1.0f;
    std::string pan;
    bool ortho = false;
    std::vector<std::string> select;
    float point_size = 2.0f;
    float tint = ViewState{}.tint_opacity;
    bool no_overlay = false, no_planes = false, no_legend = false;
    int samples = 4;
    int max_points = 0;
    int bench = 0;
    bool force = false;
};

ColorMode parseColor(const std::string& text) {
    for (ColorMode m : kColorModes)
        if (text == toString(m)) return m;
    throw OptionsError("--color: expected slope, neighbor, threshold, kurtosis, picks, elevation, psafe or unseen, got '" +
                       text + "'");
}

ViewMode parseView(const std::string& text) {
    if (text == "2d" || text == "2D") return ViewMode::View2D;
    if (text == "3d" || text == "3D") return ViewMode::View3D;
    throw OptionsError("--view: expected 2d or 3d, got '" + text + "'");
}

std::pair<int, int> parseSize(const std::string& text) {
    return parseIntPair(text, "--size", "xX", 1, 16384, "WIDTHxHEIGHT from 1x1 to 16384x16384 such as 1024x768");
}

// A number as a person writes it (32, 0.25): for the flags' messages.
std::string shortNumber(double v) { return (std::ostringstream() << v).str(); }

std::string formatPose(const CameraPose& p) {
    char text[160];
    std::snprintf(text, sizeof text, "%.3f,%.3f,%.3f,%.1f,%.1f,%.1f", p.x, p.y, p.z, p.roll, p.pitch, p.yaw);
    return text;
}

// The picture the flags ask for, all of them checked before the scene is read: the view (but for
// the 3D camera's home, which the scene gives), the --camera pose and the --size.
struct RenderPlan {
    ViewState view;
    std::optional<std::array<double, 6>> camera;  // X, Y, Z, roll, pitch, yaw
    int width = 0, height = 0;                     // 0: the image's
};

RenderPlan planOf(const RenderArgs& a, const AnalysisOptions& options) {
    if (a.bench < 0) throw OptionsError("--bench: expected a number of frames, got " + std::to_string(a.bench));
    if (!(a.point_size >= 1.0f && a.point_size <= 64.0f))
        throw OptionsError("--point-size: expected 1 to 64 pixels");
    if (!(a.tint >= 0.0f && a.tint <= 1.0f)) throw OptionsError("--tint: expected 0 to 1");
    if (a.samples < 0 || a.samples > 16) throw OptionsError("--samples: expected 0 (none) to 16");
    if (a.max_points < 0) throw OptionsError("--max-points: expected 0 (all) or a positive count");
    RenderPlan plan;
    ViewState& view = plan.view;
    view.mode = parseView(a.view);
    view.color = parseColor(a.color);
    view.point_size = a.point_size;
    view.tint_opacity = a.tint;
    view.overlay3d = !a.no_overlay;
    view.show_planes = !a.no_planes;
    view.show_color_bar = !a.no_legend;
    view.max_points = a.max_points;
    for (const std::string& cell : a.select) {
        const std::vector<double> rc = parseNumbers(cell, "--select (ROW,COL such as 3,4)", 2);
        const int r = static_cast<int>(rc[0]), c = static_cast<int>(rc[1]);
        if (r != rc[0] || c != rc[1] || r < 0 || c < 0 || r >= options.rows || c >= options.cols)
            throw OptionsError("--select: cell '" + cell + "' is not in the " + std::to_string(options.rows) +
                               "x" + std::to_string(options.cols) + " grid (rows and columns count from 0)");
        view.selection.insert({r, c});
    }
    if (!a.camera.empty()) {
        const std::vector<double> c = parseNumbers(a.camera, "--camera (X,Y,Z,ROLL,PITCH,YAW such as 0,0,4,0,30,0)", 6);
        plan.camera = std::array<double, 6>{c[0], c[1], c[2], c[3], c[4], c[5]};
    }
    view.camera.perspective = !a.ortho;
    if (!(a.zoom >= kMinImageZoom && a.zoom <= kMaxImageZoom))
        throw OptionsError("--zoom must be " + shortNumber(kMinImageZoom) + " to " + shortNumber(kMaxImageZoom) +
                           ", got " + shortNumber(a.zoom));
    view.image.zoom = a.zoom;
    if (!a.pan.empty()) {
        const std::vector<double> p = parseNumbers(a.pan, "--pan (X,Y in widths and heights of the fitted image such as 0.25,-0.1)", 2);
        view.image.pan_x = static_cast<float>(p[0]);
        view.image.pan_y = static_cast<float>(p[1]);
        const ImageView kept = clampImageView(view.image);
        if (kept.pan_x != view.image.pan_x || kept.pan_y != view.image.pan_y)
            throw OptionsError("--pan " + a.pan + " moves the image off the view at zoom " + shortNumber(a.zoom) +
                               " (at most " + shortNumber(kept.pan_x) + "," + shortNumber(kept.pan_y) + " that way)");
    }
    if (!a.size.empty()) std::tie(plan.width, plan.height) = parseSize(a.size);
    return plan;
}

// The 3D camera fitted to the scene, then the --camera pose over it. The pivot stays at the
// cloud's centre, so angles turn the cloud about itself.
void placeCamera(RenderPlan& plan, const Scene& scene) {
    ViewState& view = plan.view;
    const bool perspective = view.camera.perspective;
    view.home = fitCameraToScene(scene, static_cast<float>(plan.width) / plan.height);
    view.camera = view.home;
    view.camera.perspective = perspective;
    if (!plan.camera) return;
    const std::array<double, 6>& c = *plan.camera;
    view.camera.x = static_cast<float>(c[0]);
    view.camera.y = static_cast<float>(c[1]);
    view.camera.z = static_cast<float>(c[2]);
    view.camera.roll = static_cast<float>(c[3]);
    view.camera.pitch = static_cast<float>(c[4]);
    view.camera.yaw = static_cast<float>(c[5]);
}

// --bench: `frames` more frames, each timed to the GL's end, their mean and max printed.
void benchFrames(OffscreenContext& context, Renderer& renderer, const RenderPlan& plan, int frames, std::size_t points) {
    // Two figures a frame: the drawing (done when the GL is, not when the calls return), and the
    // multisampled picture resolved into one that can be read or shown, which a window's frame
    // also does (docs/performance.md compares the two with the window's).
    double total = 0, worst = 0, resolved = 0;
    for (int k = 0; k < frames; ++k) {
        const auto start = std::chrono::steady_clock::now();
        renderer.draw(plan.view, plan.width, plan.height);
        glFinish();
        const double ms = millisecondsSince(start);
        context.resolveAndFinish();
        resolved += millisecondsSince(start);
        total += ms;
        worst = std::max(worst, ms);
    }
    std::printf("%d frames of %dx%d, %s view, %zu points, on %s: mean %.2f ms, max %.2f ms; resolved: mean %.2f ms\n",
                frames, plan.width, plan.height, toString(plan.view.mode), points, context.glRenderer().c_str(),
                total / frames, worst, resolved / frames);
}

void runRender(const RenderArgs& a) {
    // Everything the user typed is checked before the scene is read or a context is made.
    const AnalysisOptions options = a.flags.resolve();
    if (a.output.empty() && a.bench <= 0) throw OptionsError("-o/--output: where should the PNG go?");
    {
        const NamedPath inputs[] = {{"scene", a.scene}};
        const NamedPath outputs[] = {{"-o", a.output}};
        checkOutputsApart(inputs, outputs);
        checkOutputs(outputs, a.force);
    }
    RenderPlan plan = planOf(a, options);

    const AnalysisOptions scene_options = a.flags.forDataSet(options, a.scene);
    const Eigen::Vector3d& up = scene_options.up;  // an unorganised cloud is seen down it
    const Scene scene = readScene(a.scene, {up.x(), up.y(), up.z()});
    const GridAnalysis analysis = analyzeScene(scene, scene_options);
    if (plan.width == 0) {
        plan.width = scene.width() > 0 ? scene.width() : 1024;
        plan.height = scene.height() > 0 ? scene.height() : 768;
    }
    placeCamera(plan, scene);

    OffscreenContext context(OffscreenOptions{plan.width, plan.height, a.samples});
    Renderer renderer(shaderDirOverride());
    renderer.setScene(scene, analysis);
    renderer.draw(plan.view, plan.width, plan.height);
    glFinish();
    if (a.bench > 0) benchFrames(context, renderer, plan, a.bench, scene.points.size());
    if (a.output.empty()) return;
    // GL's rows as read, bottom first, encoded in that order: no flipped or widened copy.
    const std::vector<std::uint8_t> rgb = context.readRgb(RowOrder::BottomFirst);
    writeFileAtomically(a.output, encodePng(rgb.data(), plan.width, plan.height, 3, RowOrder::BottomFirst), a.force);
    if (a.bench <= 0)
        std::printf("wrote %s (%dx%d, %s view, %s colours, camera %s%s)\n", a.output.c_str(), plan.width, plan.height,
                    toString(plan.view.mode), toString(plan.view.color), formatPose(plan.view.camera).c_str(),
                    a.ortho ? ", orthographic" : "");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render", "draw the viewer's 2D or 3D picture of a data set into a PNG, with no display (EGL)");
    cmd->add_option("scene", args->scene, "data set (.ppm with embedded points)")->required();
    cmd->add_option("-o,--output", args->output, "PNG to write (a new file unless --force)");
    addAnalysisFlags(cmd, args->flags);
    cmd->add_option("--view", args->view, "2d: the image with the grid tinted; 3d: the cloud and planes")
        ->capture_default_str();
    cmd->add_option("--color", args->color, "slope, neighbor, threshold, kurtosis, picks, elevation, psafe or unseen (F1..F8)")
        ->capture_default_str();
    cmd->add_option("--size", args->size, "picture size as WIDTHxHEIGHT (default: the image's)");
    cmd->add_option("--camera", args->camera,
                    "3D camera as x,y,z,roll,pitch,yaw (metres, degrees) about the cloud's centre; "
                    "default: the fitted home pose, printed after rendering");
    cmd->add_flag("--ortho", args->ortho, "orthographic instead of perspective projection");
    cmd->add_option("--zoom", args->zoom, "2D: zoom into the image, 1 (fitted) to 32, as the wheel does")
        ->capture_default_str();
    cmd->add_option("--pan", args->pan, "2D: move the zoomed image by X,Y widths and heights of the fitted image (x right, y down)");
    cmd->add_option("--select", args->select, "select cell ROW,COL (framed in white in 2D, white in 3D; repeat for more)");
    cmd->add_option("--point-size", args->point_size, "point size in pixels")->capture_default_str();
    cmd->add_option("--tint", args->tint, "2D: how strongly the colour mode tints the image, 0..1")
        ->capture_default_str();
    cmd->add_flag("--no-overlay", args->no_overlay, "2D: no 3D points and planes over selected cells (key 5)");
    cmd->add_flag("--no-planes", args->no_planes, "3D: hide the planes (key B)");
    cmd->add_flag("--no-legend", args->no_legend, "no colour bar");
    cmd->add_option("--samples", args->samples, "multisampling, 0 for none")->capture_default_str();
    cmd->add_option("--max-points", args->max_points,
                    "3D: draw at most this many points (an even subsample), 0 for all")
        ->capture_default_str();
    cmd->add_option("--bench", args->bench, "draw this many frames and print their mean and max time (ms)");
    cmd->add_flag("--force", args->force, "replace the output file if it exists");
    cmd->callback([args] { runRender(*args); });
}

}  // namespace landsite::cli
