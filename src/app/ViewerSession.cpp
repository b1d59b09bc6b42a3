#include "landsite/app/ViewerSession.h"

#include <cstdio>
#include <system_error>
#include <utility>

#include "landsite/app/Selection.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/core/Error.h"
#include "landsite/core/Timing.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/PointCloudFile.h"
#include "landsite/render/Camera.h"

namespace landsite::app {

namespace {

// Keeps the log from growing without end over a long session.
constexpr std::size_t kMaxMessages = 200;

// A live frame's analysis with the memory's sites in place of its own: those the frame sees (the
// view draws and selects sites by their cells), ranked afresh.
std::shared_ptr<const GridAnalysis> withRememberedSites(const GridAnalysis& frame, const GroundMemory& memory) {
    auto analysis = std::make_shared<GridAnalysis>(frame);
    analysis->sites = rememberedSites(memory, frame, Eigen::Vector2d::Zero());
    std::erase_if(analysis->sites, [](const LandingSite& site) { return site.row < 0; });
    for (std::size_t k = 0; k < analysis->sites.size(); ++k) analysis->sites[k].rank = static_cast<int>(k) + 1;
    return analysis;
}

}  // namespace

ViewerSession::ViewerSession(AnalysisOptions options, std::filesystem::path output_dir)
    : options_(std::move(options)), output_dir_(std::move(output_dir)) {
    options_.check();
}

void ViewerSession::say(std::string text, bool error) {
    messages_.push_back({std::move(text), error, std::chrono::steady_clock::now()});
    if (messages_.size() > kMaxMessages) messages_.erase(messages_.begin());
}

void ViewerSession::open(const std::filesystem::path& path) {
    std::error_code ec;
    loading_path_ = path;
    loading_bytes_ = std::filesystem::file_size(path, ec);
    if (ec) loading_bytes_ = 0;
    loading_since_ = std::chrono::steady_clock::now();
    // A fresh flag per load: an older load still running must not flip the new one's stage.
    loading_analysing_ = std::make_shared<std::atomic<bool>>(false);

    const AnalysisOptions options = options_;
    const std::uint64_t version = options_version_;
    auto analysing = loading_analysing_;
    loads_.submit([path, options, version, analysing] {
        Loaded loaded;
        loaded.path = path;
        loaded.options_version = version;
        try {
            auto start = std::chrono::steady_clock::now();
            auto scene = std::make_shared<Scene>(readScene(path, {options.up.x(), options.up.y(), options.up.z()}));
            loaded.read_ms = millisecondsSince(start);
            analysing->store(true);
            start = std::chrono::steady_clock::now();
            loaded.analysis = std::make_shared<const GridAnalysis>(analyzeScene(*scene, options));
            loaded.analyze_ms = millisecondsSince(start);
            loaded.scene = std::move(scene);
        } catch (const std::exception& e) {
            // Caught here rather than by the runner so that the message names this job's file
            // even when another open() has been queued since.
            loaded.error = e.what();
        }
        return loaded;
    });
}

void ViewerSession::setOptions(const AnalysisOptions& options) {
    AnalysisOptions checked = options;
    try {
        checked.check();
    } catch (const Error& e) {
        say(e.what(), true);
        return;
    }
    options_ = checked;
    ++options_version_;
    memory_.clear();  // what it remembers was judged by the old limits
    if (scene_) submitAnalysis();
}

void ViewerSession::submitAnalysis() {
    auto scene = scene_;
    const AnalysisOptions options = options_;
    analyses_.submit([scene, options] {
        Analysed done;
        done.scene = scene;
        done.analysis = std::make_shared<const GridAnalysis>(analyzeScene(*scene, options));
        return done;
    });
}

void ViewerSession::acceptAnalysis(std::shared_ptr<const GridAnalysis> analysis) {
    analysis_ = std::move(analysis);
    clipSelection(view_, analysis_->rows(), analysis_->cols());
}

ViewerSession::Changes ViewerSession::poll() {
    Changes changes;
    if (auto loaded = loads_.take()) {
        if (!loaded->value) {
            say("could not open " + loading_path_.string() + ": " + loaded->error, true);
        } else if (const std::string& why = loaded->value->error; !why.empty()) {
            // The reader's messages begin with the file's name; say it once.
            const std::string name = loaded->value->path.string();
            say("could not open " + (why.rfind(name, 0) == 0 ? why : name + ": " + why), true);
        } else {
            Loaded& l = *loaded->value;
            scene_path_ = l.path;
            load_ms_ = l.read_ms;
            analysis_ms_ = l.analyze_ms;
            showScene(std::move(l.scene), std::move(l.analysis), true);
            changes.scene = changes.analysis = true;
            char line[160];
            std::snprintf(line, sizeof line, "opened %s: %zu points, %dx%d image (read %.0f ms, analysis %.0f ms)",
                          sceneName().c_str(), scene_->points.size(), scene_->width(), scene_->height(),
                          load_ms_, analysis_ms_);
            say(line);
            // The limits moved while it loaded: analyse it again with the new ones.
            if (l.options_version != options_version_) submitAnalysis();
        }
    }
    if (auto captured = captures_.take()) acceptCapture(*captured, changes);
    // Live: the next frame as soon as the last is in.
    if (live_ && rig_ && !captures_.busy()) submitCapture();
    if (auto analysed = analyses_.take()) {
        if (!analysed->value) {
            say("analysis failed: " + analysed->error, true);
        } else if (analysed->value->scene == scene_) {
            // Any analysis of the scene on show is newer than the one shown (take() hands out only
            // newer results), so it is shown even while the slider keeps moving; one of a scene
            // since replaced is dropped.
            acceptAnalysis(std::move(analysed->value->analysis));
            analysis_ms_ = analysed->seconds * 1000.0;
            changes.analysis = true;
        }
    }
    return changes;
}

std::optional<ViewerSession::LoadProgress> ViewerSession::loadProgress() const {
    if (!loads_.busy()) return std::nullopt;
    LoadProgress progress;
    progress.path = loading_path_;
    progress.bytes = loading_bytes_;
    progress.analysing = loading_analysing_->load();
    progress.seconds = millisecondsSince(loading_since_) / 1000.0;
    return progress;
}

std::optional<std::filesystem::path> ViewerSession::save() {
    if (!scene_) {
        say("nothing to save: open a scene first (I, or drop a file on the window)", true);
        return std::nullopt;
    }
    try {
        const std::filesystem::path path = writeDataSetNumbered(*scene_, output_dir_);
        say("saved " + path.string());
        return path;
    } catch (const std::exception& e) {
        say(std::string("could not save: ") + e.what(), true);
        return std::nullopt;
    }
}

void ViewerSession::showScene(std::shared_ptr<const Scene> scene, std::shared_ptr<const GridAnalysis> analysis,
                              bool fit_camera) {
    scene_ = std::move(scene);
    view_.selection.clear();
    view_.has_last_selected = false;
    acceptAnalysis(std::move(analysis));
    if (!fit_camera) return;
    const CameraPose fitted = fitCameraToScene(*scene_, aspect_, view_.home.fov_deg);
    view_.home = fitted;
    view_.home.perspective = view_.camera.perspective;
    view_.camera = view_.home;
    view_.image = ImageView{};  // a new scene is seen whole, as its camera is fitted to it
}

bool ViewerSession::setCaptureSource(const CaptureSetup& setup) {
    setLive(false);
    captures_.waitIdle();  // a job on the old rig finishes before the rig is replaced
    rig_.reset();
    captured_frames_ = 0;
    capture_times_ = {};
    capture_setup_ = setup;
    return openRig();
}

bool ViewerSession::openRig() {
    const CaptureSetup& setup = *capture_setup_;
    try {
        setup.stereo.check();
        auto rig = std::make_shared<CaptureRig>(
            CaptureRig{openFrameSource(parseSourceSpec(setup.source), setup.source_options),
                       FrameToScene(setup.stereo, setup.calibration)});
        say("capture source: " + rig->source->describe() + " (C: one frame, L: live)");
        for (const std::string& warning : rig->source->warnings()) say(warning, true);
        rig_ = std::move(rig);
        return true;
    } catch (const std::exception& e) {
        capture_unavailable_ = std::string("capture source ") + setup.source + " is not available: " + e.what();
        say(capture_unavailable_, true);
        return false;
    }
}

void ViewerSession::submitCapture() {
    auto rig = rig_;
    const AnalysisOptions options = options_;
    const std::uint64_t version = options_version_;
    captures_.submit([rig, options, version] {
        Captured captured;
        captured.options_version = version;
        auto start = std::chrono::steady_clock::now();
        std::optional<StereoFrame> frame;
        try {
            frame = rig->source->next();
        } catch (const DeviceError& e) {
            captured.source_failed = e.what();
            captured.rig = rig;
            return captured;
        }
        captured.times.capture_ms = millisecondsSince(start);
        if (!frame) return captured;  // the source has ended
        captured.name = frame->name;
        FrameToScene::Result r = rig->to_scene.convert(*frame, *rig->source);
        captured.times.rectify_ms = r.times.rectify_ms;
        captured.times.match_ms = r.times.match_ms;
        captured.times.reproject_ms = r.times.reproject_ms;
        auto scene = std::make_shared<const Scene>(std::move(r.scene));
        start = std::chrono::steady_clock::now();
        captured.analysis = std::make_shared<const GridAnalysis>(analyzeScene(*scene, options));
        captured.times.analyse_ms = millisecondsSince(start);
        captured.scene = std::move(scene);
        return captured;
    });
}

void ViewerSession::acceptCapture(LatestJobRunner<Captured>::Finished& finished, Changes& changes) {
    std::string why = finished.error;
    if (finished.value && !finished.value->source_failed.empty()) {
        // An unplugged camera's handle stays dead (a camera plugged in again is a new device, at
        // a new address), and a halted or silent one needs its stream set up again: the source is
        // closed, and the next C or L opens it anew instead of asking the dead one for ever.
        say("capture failed: " + finished.value->source_failed + (live_ ? " (live mode off)" : "") + "; C or L opens " +
                capture_setup_->source + " again",
            true);
        live_ = false;
        if (rig_ == finished.value->rig) rig_.reset();
        return;
    }
    if (finished.value && !finished.value->scene) why = rig_ ? rig_->source->describe() + " has no more frames" : "ended";
    if (!why.empty()) {
        say("capture failed: " + why + (live_ ? " (live mode off)" : ""), true);
        live_ = false;
        return;
    }
    Captured& c = *finished.value;
    const bool fit = !live_ || !live_fitted_ || !scene_;
    if (live_) {
        const auto now = std::chrono::steady_clock::now();
        if (live_fitted_) {
            const double ms = std::chrono::duration<double, std::milli>(now - last_live_frame_).count();
            // Smoothed a little so that the panel's figure can be read while it updates.
            if (ms > 0) live_fps_ = live_fps_ > 0 ? 0.7 * live_fps_ + 0.3 * (1000.0 / ms) : 1000.0 / ms;
        }
        last_live_frame_ = now;
        live_fitted_ = true;
    }
    // The memory fuses elevation maps, which the thesis's criteria do not build: under them a live
    // frame shows its own sites.
    if (live_ && c.options_version == options_version_ && c.analysis->options.criteria == Criteria::Landsite) {
        memory_.add(c.analysis->elevation);
        c.analysis = withRememberedSites(*c.analysis, memory_);
    }
    scene_path_ = c.name;
    load_ms_ = c.times.capture_ms + c.times.rectify_ms + c.times.match_ms + c.times.reproject_ms;
    analysis_ms_ = c.times.analyse_ms;
    capture_times_ = c.times;
    ++captured_frames_;
    showScene(std::move(c.scene), std::move(c.analysis), fit);
    changes.scene = changes.analysis = true;
    if (!live_) {
        char line[200];
        std::snprintf(line, sizeof line, "captured %s: %zu points (capture %.0f, stereo %.0f, analysis %.0f ms)",
                      c.name.c_str(), scene_->points.size(), c.times.capture_ms,
                      c.times.rectify_ms + c.times.match_ms + c.times.reproject_ms, c.times.analyse_ms);
        say(line);
    }
    if (c.options_version != options_version_) submitAnalysis();
}

bool ViewerSession::haveRig() {
    if (rig_) return true;
    if (!capture_setup_) {
        say(capture_unavailable_, true);
        return false;
    }
    return openRig();  // it says why when it does not open
}

void ViewerSession::capture() {
    if (haveRig()) submitCapture();
}

void ViewerSession::setLive(bool on) {
    if (on == live_) return;
    if (on && !haveRig()) return;
    live_ = on;
    live_fitted_ = false;
    live_fps_ = 0;
    if (live_) memory_.clear();
    if (live_) {
        say("live capture on (L to stop)");
        if (!captures_.busy()) submitCapture();
    } else if (rig_) {
        say("live capture off");
    }
}

void ViewerSession::waitIdle() {
    // A load may queue an analysis when it is taken; poll() is the caller's to do.
    loads_.waitIdle();
    captures_.waitIdle();
    analyses_.waitIdle();
}

}  // namespace landsite::app
