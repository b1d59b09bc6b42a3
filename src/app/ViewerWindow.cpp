#include "ViewerWindow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include "PanelViewSection.h"
#include "landsite/app/CellSummary.h"
#include "landsite/app/Screenshot.h"
#include "landsite/app/ViewStateJson.h"
#include "landsite/core/Error.h"
#include "landsite/core/Timing.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/report/Report.h"

namespace landsite::app {

namespace {

constexpr double kFrameCapSeconds = 1.0 / 60.0;
constexpr std::chrono::milliseconds kStatsPeriod{500};
constexpr std::size_t kFrameIntervalsKept = 4096;

std::string glfwErrorText() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "no reason given";
}

}  // namespace

GlfwLibrary::GlfwLibrary() {
    if (!glfwInit())
        throw Error("no window: GLFW could not start (" + glfwErrorText() + "); " + kNoWindowHint);
}

// ImGui's context and its two back ends, torn down in reverse with the context still current.
struct ImGuiScope {
    explicit ImGuiScope(GLFWwindow* window, float content_scale) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        styleImGui(content_scale);
        // true: ImGui installs its callbacks and chains to the viewer's, which are set first.
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiScope() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiScope(const ImGuiScope&) = delete;
    ImGuiScope& operator=(const ImGuiScope&) = delete;
};

ViewerWindow::ViewerWindow(const ViewerOptions& options)
    : options_(options), session_(options.analysis, options.output_dir) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    // The view is drawn offscreen, multisampled and with its own depth; the window's own buffer
    // holds only copies and ImGui, which need neither.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    window_.reset(glfwCreateWindow(options.width, options.height, "landsite", nullptr, nullptr));
    if (!window_)
        throw Error("no window: could not open an OpenGL 3.3 core window (" + glfwErrorText() + "); " +
                    kNoWindowHint);
    GLFWwindow* w = window_.get();
    glfwMakeContextCurrent(w);
    glfwSwapInterval(options.vsync ? 1 : 0);
    glfwSetWindowSizeLimits(w, 480, 320, GLFW_DONT_CARE, GLFW_DONT_CARE);
    setCallbacks();

    float scale_x = 1, scale_y = 1;
    glfwGetWindowContentScale(w, &scale_x, &scale_y);
    imgui_ = std::make_unique<ImGuiScope>(w, scale_x);
    panel_.width *= std::max(1.0f, scale_x);
    panel_.editing = session_.options();

    renderer_ = std::make_unique<Renderer>(options.shader_dir);
    applyPointBudget(options);
    if (options.capture) session_.setCaptureSource(*options.capture);

    if (!options.scene.empty()) {
        panel_.path = options.scene.string();
        panel_.folder = std::filesystem::absolute(options.scene).parent_path();
        session_.open(options.scene);
    }
    updateTitle();
}

void ViewerWindow::applyPointBudget(const ViewerOptions& options) {
    if (options.max_points) {
        session_.view().max_points = *options.max_points;
        return;
    }
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer = name ? name : "";
    if (renderer.find("llvmpipe") == std::string::npos && renderer.find("softpipe") == std::string::npos) return;
    session_.view().max_points = kSoftwareGlPointBudget;
    panel_.point_budget_reason = "software GL (" + renderer.substr(0, renderer.find(' ')) + ")";
    session_.say(pointBudgetLine(panel_.point_budget_reason, kSoftwareGlPointBudget) + "; --max-points 0 for all");
}

ViewerWindow::~ViewerWindow() {
    // GL objects go while the context is current, before the window does.
    glfwMakeContextCurrent(window_.get());
    renderer_.reset();
    imgui_.reset();
}

ViewerWindow::Layout ViewerWindow::layout() const {
    Layout l;
    glfwGetWindowSize(window_.get(), &l.window_w, &l.window_h);
    glfwGetFramebufferSize(window_.get(), &l.fb_w, &l.fb_h);
    l.window_w = std::max(l.window_w, 1);
    l.window_h = std::max(l.window_h, 1);
    l.fb_w = std::max(l.fb_w, 1);
    l.fb_h = std::max(l.fb_h, 1);
    l.scale_x = static_cast<float>(l.fb_w) / l.window_w;
    l.scale_y = static_cast<float>(l.fb_h) / l.window_h;
    l.view_x = panel_.visible ? std::min(panel_.width, l.window_w - 1.0f) : 0.0f;
    l.view_w = l.window_w - l.view_x;
    l.view_px_x = static_cast<int>(std::lround(l.view_x * l.scale_x));
    l.view_px_w = std::max(1, l.fb_w - l.view_px_x);
    l.view_px_h = l.fb_h;
    return l;
}

void ViewerWindow::updateTitle() {
    std::string title;
    if (!session_.scene() && session_.loadProgress())
        title = "landsite \xE2\x80\x94 loading " + session_.loadProgress()->path.filename().string() + "\xE2\x80\xA6";
    else
        title = windowTitle(session_.sceneName(), session_.view(), session_.analysis());
    if (title != title_) {
        title_ = title;
        glfwSetWindowTitle(window_.get(), title_.c_str());
    }
}

bool ViewerWindow::busy() const {
    return session_.loading() || session_.analysing() || session_.capturing() || session_.live() ||
           !held_.empty() || drag_.active || settle_frames_ > 0 || screenshot_requested_ || options_.exit_after_frames > 0 ||
           ImGui::GetIO().WantTextInput;  // the text cursor blinks
}

void ViewerWindow::saveScreenshot(const Layout& l) {
    screenshot_requested_ = false;
    // The view as the renderer drew it (with its colour bar), without the panel: what a
    // supervisor passes on. The rows come bottom first from GL and are encoded in that order.
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(l.view_px_w) * l.view_px_h * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(l.view_px_x, 0, l.view_px_w, l.view_px_h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    try {
        const auto path = screenshotPath(options_.output_dir, std::chrono::system_clock::now());
        writeScreenshot(rgb, l.view_px_w, l.view_px_h, path, RowOrder::BottomFirst);
        screenshots_.push_back(path.string());
        session_.say("screenshot " + path.string());
    } catch (const std::exception& e) {
        session_.say(std::string("could not write the screenshot: ") + e.what(), true);
    }
}

void ViewerWindow::drawFrame() {
    const auto start = Clock::now();
    const double since_last = std::chrono::duration<double>(start - last_frame_).count();
    last_frame_ = start;

    Layout l = layout();
    session_.setAspect(static_cast<float>(l.view_px_w) / l.view_px_h);
    const ViewerSession::Changes changes = session_.poll();
    // A new analysis of the scene on show (a slider moved) keeps the uploaded image and points
    // when the grid is the same; a new scene or grid uploads everything.
    if (changes.analysis && session_.scene() && session_.analysis() &&
        (changes.scene || !renderer_->setAnalysis(*session_.analysis())))
        renderer_->setScene(*session_.scene(), *session_.analysis());
    if (changes.scene) panel_.editing = session_.options();
    applyHeldKeys(std::min(since_last, 0.1));

    if (swallow_chars_) {
        ImGui::GetIO().InputQueueCharacters.resize(0);
        swallow_chars_ = false;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    latchTappedKeys();
    ImGui::NewFrame();
    releaseTappedKeys();
    // The timing figures change twice a second: readable, and the panel is not drawn again on
    // every frame for a new last digit (PanelLayer keeps it while it does not change).
    if (start - stats_shown_at_ >= kStatsPeriod) {
        shown_stats_ = FrameStats{frame_ms_, fps_};
        stats_shown_at_ = start;
    }
    const PanelRequests requests = drawPanel(session_, panel_, shown_stats_, static_cast<float>(l.window_h));
    if (requests.reset_view) applyAction(session_.view(), ViewAction::ResetView, steps(), session_.analysis());
    if (requests.capture) session_.capture();
    if (requests.screenshot) screenshot_requested_ = true;
    l = layout();  // the panel may have been resized or hidden
    drawHelpOverlay(session_.view(), l.view_x, l.view_w, static_cast<float>(l.window_h));
    const StatusOverlay status = drawStatusOverlay(session_, l.view_x, l.view_w, static_cast<float>(l.window_h));
    // ImGui fits the status bar to a new text a frame later; an idle window would show the old
    // size, cutting the text, for up to half a second: the next frames are drawn at once.
    if (status.text != last_status_text_) settle_frames_ = std::max(settle_frames_, 2);
    last_status_text_ = status.text;
    // The status bar, in the view's pixels: the legend keeps out of it.
    const WindowRect& bar = status.rect;
    const WindowRect covered[] = {
        {(bar.x0 - l.view_x) * l.scale_x, bar.y0 * l.scale_y, (bar.x1 - l.view_x) * l.scale_x, bar.y1 * l.scale_y}};
    ImGui::Render();

    // No clear of the window: the view's copy covers all but the panel's strip, which
    // panel_layer_ fills.
    target_.bind(l.view_px_w, l.view_px_h);
    glViewport(0, 0, l.view_px_w, l.view_px_h);
    renderer_->draw(session_.view(), l.view_px_w, l.view_px_h, covered);
    target_.blitToWindow(l.view_px_x, 0);
    glViewport(0, 0, l.fb_w, l.fb_h);
    if (screenshot_requested_) saveScreenshot(l);
    panel_layer_.draw(*ImGui::GetDrawData(), l.view_px_x, l.fb_h, kBackground);

    updateTitle();
    const double work_ms = millisecondsSince(start);
    frame_ms_ = frames_ == 0 ? work_ms : 0.9 * frame_ms_ + 0.1 * work_ms;
    if (since_last > 0) fps_ = frames_ == 0 ? 1.0 / since_last : 0.9 * fps_ + 0.1 / since_last;
    if (frames_ > 0 && !session_.loading()) {
        if (frame_intervals_ms_.size() >= kFrameIntervalsKept)  // an open viewer runs for hours
            frame_intervals_ms_.erase(frame_intervals_ms_.begin(), frame_intervals_ms_.begin() + kFrameIntervalsKept / 2);
        frame_intervals_ms_.push_back(since_last * 1e3);
    }
    glfwSwapBuffers(window_.get());
    ++frames_;
    if (settle_frames_ > 0) --settle_frames_;
}

void ViewerWindow::run() {
    GLFWwindow* w = window_.get();
    while (!glfwWindowShouldClose(w)) {
        // Idle: sleep until an event (at most half a second). Busy: cap at 60 frames a second,
        // which also keeps a context without vsync from spinning a core.
        double timeout = 0.5;
        if (busy()) {
            const double since = std::chrono::duration<double>(Clock::now() - last_frame_).count();
            timeout = std::max(0.0, kFrameCapSeconds - since);
        }
        if (timeout > 0)
            glfwWaitEventsTimeout(timeout);
        else
            glfwPollEvents();
        drawFrame();
        // Scripts count frames from when the scene they named is on show (or failed to load).
        if (!session_.loading()) ++counted_frames_;
        if (options_.exit_after_frames > 0 && counted_frames_ >= options_.exit_after_frames)
            glfwSetWindowShouldClose(w, GLFW_TRUE);
    }
    writeReport();
    // The window said why the named scene did not open; a script learns it from the exit status.
    if (!options_.scene.empty() && !session_.scene()) {
        std::string why = "could not open " + options_.scene.string();
        for (auto m = session_.messages().rbegin(); m != session_.messages().rend(); ++m)
            if (m->error) {
                why = m->text;
                break;
            }
        throw InputError(why);
    }
}

void ViewerWindow::writeReport() const {
    if (options_.report_state.empty()) return;
    const Layout l = layout();
    nlohmann::json report;
    report["format"] = "landsite.viewer-state/1";
    report["view"] = viewStateToJson(session_.view());
    report["title"] = title_;
    if (const Scene* scene = session_.scene())
        report["scene"] = {{"path", session_.scenePath().string()},
                           {"points", scene->points.size()},
                           {"width", scene->width()},
                           {"height", scene->height()}};
    else
        report["scene"] = nullptr;
    if (const GridAnalysis* a = session_.analysis()) {
        report["analysis"] = {{"rows", a->rows()},
                              {"cols", a->cols()},
                              {"safe", a->count(Verdict::Safe)},
                              {"unsafe", a->count(Verdict::Unsafe)},
                              {"unknown", a->count(Verdict::Unknown)},
                              {"sites", a->sites.size()},
                              {"max_slope_deg", a->options.max_slope_deg},
                              {"vehicle_radius_m", a->options.vehicle_radius_m}};
        const ViewState& v = session_.view();
        if (v.has_last_selected && v.last_selected.first < a->rows() && v.last_selected.second < a->cols())
            report["last_selected_summary"] = describeCell(a->cell(v.last_selected.first, v.last_selected.second));
    } else {
        report["analysis"] = nullptr;
    }
    report["window"] = {{"width", l.window_w}, {"height", l.window_h}};
    report["view_rect"] = {{"x", l.view_x}, {"y", 0}, {"width", l.view_w}, {"height", l.window_h}};
    report["panel_visible"] = panel_.visible;
    nlohmann::json items = nlohmann::json::object();
    for (const auto& [name, r] : panel_.item_rects) items[name] = {{"x0", r[0]}, {"y0", r[1]}, {"x1", r[2]}, {"y1", r[3]}};
    report["panel_items"] = items;
    report["max_points"] = session_.view().max_points;
    report["capture_source"] = session_.hasCaptureSource();
    report["captured_frames"] = session_.capturedFrames();
    const CaptureTimes& t = session_.captureTimes();
    report["capture_ms"] = {{"capture", t.capture_ms}, {"rectify", t.rectify_ms}, {"match", t.match_ms},
                            {"reproject", t.reproject_ms}, {"analyse", t.analyse_ms}};
    report["frames"] = frames_;
    report["panel_layer"] = {{"redraws", panel_layer_.redraws()}, {"reuses", panel_layer_.reuses()}};
    report["frame_ms"] = frame_ms_;  // CPU time per frame, smoothed (the GPU's share is not in it)
    report["fps"] = fps_;
    // The median time from one frame to the next since the scene was on show: what a benchmark
    // reads (scripts/bench-window.sh), steadier than the smoothed figures above.
    std::vector<double> intervals = frame_intervals_ms_;
    if (intervals.empty()) {
        report["frame_interval_ms"] = nullptr;
    } else {
        std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
        report["frame_interval_ms"] = {{"median", intervals[intervals.size() / 2]}, {"frames", intervals.size()}};
    }
    report["screenshots"] = screenshots_;
    report["saved"] = saved_;
    nlohmann::json messages = nlohmann::json::array();
    for (const StatusMessage& m : session_.messages()) messages.push_back({{"text", m.text}, {"error", m.error}});
    report["messages"] = messages;
    writeFileAtomically(options_.report_state, formatJson(report), false);
}

}  // namespace landsite::app
