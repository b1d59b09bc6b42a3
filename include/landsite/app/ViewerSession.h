#pragma once
// Everything the viewer knows apart from its window: the scene on show and its analysis, the view
// state, the limits being edited, and the background work that loads scenes and re-runs the
// analysis. No OpenGL here, so tests drive it headless. The window calls poll() once a frame and
// never waits on a load or an analysis: both run on worker threads and the newest request wins.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/analysis/GroundMemory.h"
#include "landsite/app/LatestJobRunner.h"
#include "landsite/capture/FrameSources.h"
#include "landsite/capture/FrameToScene.h"
#include "landsite/core/Scene.h"
#include "landsite/render/ViewState.h"

namespace landsite::app {

// Where key C and live mode take frames from: `landsite view --source SPEC [--calib FILE]`.
struct CaptureSetup {
    std::string source = "sim";          // sim, usb[:VID:PID], v4l2:/dev/videoN, replay:DIR
    FrameSourceOptions source_options;
    StereoOptions stereo;
    std::filesystem::path calibration;   // --calib; empty: the frame's or the source's own
};

// How long each stage of the last captured frame took, milliseconds.
struct CaptureTimes {
    double capture_ms = 0, rectify_ms = 0, match_ms = 0, reproject_ms = 0, analyse_ms = 0;
};

struct StatusMessage {
    std::string text;
    bool error = false;
    std::chrono::steady_clock::time_point when;
};

class ViewerSession {
public:
    // `options` are the analysis limits to start with (checked: OptionsError); saved data sets go
    // to `output_dir`.
    ViewerSession(AnalysisOptions options, std::filesystem::path output_dir);

    // Starts reading `path` and analysing it on a worker. The scene on show stays until the new
    // one is ready; if the file fails to load it stays for good and a message says why.
    void open(const std::filesystem::path& path);

    // New limits: checked (an error message and no change if they are out of range), then the
    // current scene is re-analysed on a worker. Changing them while a load runs re-analyses the
    // loaded scene with them when it arrives.
    void setOptions(const AnalysisOptions& options);
    const AnalysisOptions& options() const { return options_; }

    // The aspect ratio (width / height) of the 3D view, for fitting the home pose to a new scene.
    void setAspect(float aspect) { aspect_ = aspect; }

    struct Changes {
        bool scene = false;     // a new scene (and its analysis) is on show
        bool analysis = false;  // a new analysis of the scene on show (also true with `scene`)
    };
    // Takes whatever the workers have finished. A new scene fits the home pose to it, moves the
    // camera there and clears the selection; a new analysis with another grid drops selected
    // cells outside it.
    Changes poll();

    // Key O: writes the scene as "<timestamp>.ppm" in the output folder, never overwriting.
    // Returns the path written, or nothing (with an error message) when there is no scene or the
    // write failed.
    std::optional<std::filesystem::path> save();
    // Opens the capture source (on the calling thread: opening is quick, frames are not). If it
    // cannot be opened a message says why, the viewer goes on without it, and C or L try to open
    // it again (a camera plugged in since), saying the reason again when it still does not open.
    // A source whose frame fails with a DeviceError (a camera unplugged, halted or silent) is
    // closed, and C or L open it anew likewise: the old one's device handle never recovers.
    // Returns whether it opened.
    bool setCaptureSource(const CaptureSetup& setup);
    bool hasCaptureSource() const { return rig_ != nullptr; }
    // Key C: takes one frame on a worker, turns it into a scene and analyses it with the current
    // limits; poll() then shows it in place of the scene on show. A failed capture (no source,
    // camera gone, replay ended) leaves the scene and says why.
    void capture();
    // Key L: capture one frame after another, always showing the newest. A failed capture turns
    // it off. Turning it on without a source says why and stays off.
    // Live frames are fused into a descent's memory (GroundMemory.h, the camera taken to descend
    // straight down), emptied when live mode is switched on or the limits change; a live frame's
    // sites are the memory's that the frame sees, ranked afresh.
    void setLive(bool on);
    bool live() const { return live_; }
    const GroundMemory& memory() const { return memory_; }
    bool capturing() const { return captures_.busy(); }
    // Frames shown since the source was set (reopening it keeps the count), the stage times of the last one, and the rate of
    // live frames (0 until two have arrived).
    std::uint64_t capturedFrames() const { return captured_frames_; }
    const CaptureTimes& captureTimes() const { return capture_times_; }
    double liveFps() const { return live_fps_; }

    // Adds a line to the message log (shown in the panel, the newest also over the view).
    void say(std::string text, bool error = false);
    const std::vector<StatusMessage>& messages() const { return messages_; }

    ViewState& view() { return view_; }
    const ViewState& view() const { return view_; }
    const Scene* scene() const { return scene_.get(); }
    const GridAnalysis* analysis() const { return analysis_.get(); }
    const std::filesystem::path& scenePath() const { return scene_path_; }
    std::string sceneName() const { return scene_path_.filename().string(); }

    bool loading() const { return loads_.busy(); }
    bool analysing() const { return analyses_.busy(); }
    // What is being loaded, and for how long (for the progress line).
    struct LoadProgress {
        std::filesystem::path path;
        std::uintmax_t bytes = 0;
        bool analysing = false;  // reading is done, the analysis of it runs
        double seconds = 0;
    };
    std::optional<LoadProgress> loadProgress() const;

    double loadMs() const { return load_ms_; }        // reading the last scene
    double analysisMs() const { return analysis_ms_; }  // the last analysis

    // Blocks until the workers are idle (tests only; the window never calls it).
    void waitIdle();

private:
    struct Loaded {
        std::shared_ptr<const Scene> scene;
        std::shared_ptr<const GridAnalysis> analysis;
        std::filesystem::path path;
        double read_ms = 0, analyze_ms = 0;
        std::uint64_t options_version = 0;
        std::string error;  // why it failed; scene and analysis are empty then
    };
    struct Analysed {
        std::shared_ptr<const Scene> scene;  // what it was run on
        std::shared_ptr<const GridAnalysis> analysis;
    };
    struct CaptureRig {  // the source and its pipeline: used by one capture job at a time
        std::unique_ptr<FrameSource> source;
        FrameToScene to_scene;
    };
    struct Captured {
        std::shared_ptr<const Scene> scene;  // empty when the source has ended
        std::shared_ptr<const GridAnalysis> analysis;
        std::string name;
        CaptureTimes times;
        std::uint64_t options_version = 0;
        std::string source_failed;  // the DeviceError of the source's next(): it is closed
        std::shared_ptr<CaptureRig> rig;  // the one it was taken on (rig_ may be a newer one since)
    };
    bool openRig();  // from capture_setup_; says why not
    bool haveRig();  // the rig, opened now if there is none yet; says why not
    void submitCapture();
    void acceptCapture(LatestJobRunner<Captured>::Finished& finished, Changes& changes);
    void showScene(std::shared_ptr<const Scene> scene, std::shared_ptr<const GridAnalysis> analysis,
                   bool fit_camera);
    void submitAnalysis();
    void acceptAnalysis(std::shared_ptr<const GridAnalysis> analysis);

    AnalysisOptions options_;
    std::uint64_t options_version_ = 0;
    std::filesystem::path output_dir_;
    float aspect_ = 4.0f / 3.0f;

    ViewState view_;
    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const GridAnalysis> analysis_;
    std::filesystem::path scene_path_;
    double load_ms_ = 0, analysis_ms_ = 0;
    std::vector<StatusMessage> messages_;

    // The file being loaded, for loadProgress(); the stage flag is written by the worker.
    std::filesystem::path loading_path_;
    std::uintmax_t loading_bytes_ = 0;
    std::chrono::steady_clock::time_point loading_since_;
    std::shared_ptr<std::atomic<bool>> loading_analysing_ = std::make_shared<std::atomic<bool>>(false);

    // Capture: the rig is shared with the job running on it, so it outlives the session's end.
    std::shared_ptr<CaptureRig> rig_;
    std::optional<CaptureSetup> capture_setup_;  // what C and L open when there is no rig
    std::string capture_unavailable_ = "no capture source configured (use --source)";
    bool live_ = false;
    bool live_fitted_ = false;  // the first live frame fits the camera, later ones keep the user's view
    GroundMemory memory_;
    std::uint64_t captured_frames_ = 0;
    CaptureTimes capture_times_;
    double live_fps_ = 0;
    std::chrono::steady_clock::time_point last_live_frame_;

    // Last: their threads stop (joined) before the members above go.
    LatestJobRunner<Loaded> loads_;
    LatestJobRunner<Analysed> analyses_;
    LatestJobRunner<Captured> captures_;
};

}  // namespace landsite::app
