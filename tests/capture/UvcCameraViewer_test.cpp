// The viewer's capture from the emulated UVC camera (EmulatedUvcCamera.h) through the production
// path: `landsite view --source usb:1d6b:0102` in a real window under xvfb-run, its libusb ioctls
// answered by this process's camera over umockdev's socket, driven with xdotool. C takes a frame
// and L live frames; the camera is unplugged while live and plugged in again, and the viewer must
// run on, say why, and take frames from the camera that came back without being restarted.
//
// What the test sees while the viewer runs is the window title ("landsite — frame N": the source
// numbers its frames, the title names the scene on show) and the screenshots F12 writes; the
// --report-state JSON is written as the window closes, and its messages, in the order said, tell
// what happened in between.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "EmulatedUsb.h"
#include "EmulatedUvcCamera.h"
#include "common/Shell.h"
#include "common/SkipOrFail.h"
#include "common/Watchdog.h"
#include "common/TempFolder.h"

namespace landsite {
namespace {

using test::EmulatedUsb;
using test::EmulatedUvcCamera;
using test::UvcCameraMode;
using test::UvcCameraSpec;
using test::Watchdog;
using test::commandOutput;
using test::onPath;
using test::readText;
using test::shellQuoted;

using Clock = std::chrono::steady_clock;
const std::filesystem::path kLandsite = std::filesystem::path(LANDSITE_BINARY_DIR) / "landsite";
constexpr int kDisparity = 16;

std::vector<std::uint8_t> stereoPair(int k, const UvcCameraMode& mode) {
    return test::texturedStereoYuyv(k, mode, kDisparity);
}

UvcCameraSpec stereoCamera(int address) {
    UvcCameraSpec spec;
    spec.address = address;
    spec.modes = {{640, 240, {test::k30Fps}}};
    return spec;
}

// The frame number in a title "landsite — frame N" (the source's count); -1 when it names none.
int frameInTitle(const std::string& title) {
    static const std::regex frame("frame ([0-9]+)$");
    std::smatch m;
    return std::regex_search(title, m, frame) ? std::stoi(m[1]) : -1;
}

// `landsite view --source usb:...` in its own xvfb-run, in a process group of its own so that
// the test can end all of it (xvfb-run, Xvfb, the viewer) at once. The test drives it with
// xdotool on the display xvfb-run picked, which its script writes down.
//
// umockdev-wrapper's preload (LD_PRELOAD, UMOCKDEV_DIR) reaches every child, Xvfb and Mesa in the
// viewer included. What it redirects is /sys and the testbed's own device nodes, so Xvfb (no
// input devices) and llvmpipe (no /dev/dri in the testbed, hence software GL, as under plain
// Xvfb) run under it unchanged; and the viewer's libusb must keep it to reach the camera.
class Viewer {
public:
    Viewer(const std::filesystem::path& folder, const std::string& source) : folder_(folder) {
        const auto calib = folder / "calib.txt";
        // The camera's views are 320x240: a calibration of that size, as `landsite capture` is given.
        std::ofstream(calib) << "cam0=[400 0 160; 0 400 120; 0 0 1]\ncam1=[400 0 160; 0 400 120; 0 0 1]\n"
                                "doffs=0\nbaseline=100\nwidth=320\nheight=240\nndisp=64\n";
        state_ = folder / "state.json";
        out_ = folder / "out";
        std::filesystem::create_directory(out_);
        const auto script = folder / "viewer.sh";
        std::ofstream(script) << "set -u\n"
                                 "printf '%s\\n%s\\n' \"$DISPLAY\" \"${XAUTHORITY:-}\" > x.tmp && mv x.tmp x.env\n"
                                 "exec "
                              << shellQuoted(kLandsite) << " view --source " << source << " --calib " << shellQuoted(calib)
                              << " --size 900x600 --output-dir " << shellQuoted(out_) << " --report-state "
                              << shellQuoted(state_) << "\n";
        const int log = ::open((folder / "log.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        pid_ = fork();
        if (pid_ == 0) {
            // Only async-signal-safe calls between fork and exec: the test process has threads.
            setpgid(0, 0);
            if (chdir(folder.c_str()) != 0) _exit(126);
            dup2(log, 1);
            dup2(log, 2);
            execlp("timeout", "timeout", "150", "xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "sh",
                   script.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        ::close(log);
        if (pid_ > 0) setpgid(pid_, pid_);  // also here, so that a kill cannot come before the child's own
        // A viewer that hangs is killed with its Xvfb, and the test with it, saying where its log is.
        watchdog_.emplace("the viewer on the emulated camera hung (log: " + (folder / "log.txt").string() + ")",
                          std::chrono::seconds(120), pid_);
    }
    ~Viewer() {
        if (running()) {
            kill(-pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    pid_t group() const { return pid_; }

    bool running() {
        if (pid_ <= 0 || status_) return false;
        int raw = 0;
        if (waitpid(pid_, &raw, WNOHANG) == 0) return true;
        status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        return false;
    }

    // Waits for the window, then focuses it; false (with the log) when it never showed.
    bool waitForWindow(std::string& why) {
        const auto env = folder_ / "x.env";
        if (!poll([&] { return std::filesystem::exists(env) || !running(); }, std::chrono::seconds(60)) ||
            !std::filesystem::exists(env)) {
            why = "xvfb-run never started the viewer: " + log();
            return false;
        }
        std::istringstream lines(readText(env));
        std::string display, xauthority;
        std::getline(lines, display);
        std::getline(lines, xauthority);
        x_ = "DISPLAY=" + display + (xauthority.empty() ? "" : " XAUTHORITY=" + shellQuoted(xauthority)) + " timeout 60 xdotool ";
        // Mapped, and focused before the first key: under load a window found by its name alone
        // may not be mapped yet, and a key sent then is lost (a test waited 30 s for live frames).
        window_ = commandOutput(x_ + "search --sync --onlyvisible --name '^landsite' | head -n 1");
        if (window_.empty()) {
            why = "the viewer's window never showed: " + log();
            return false;
        }
        commandOutput(x_ + "windowfocus --sync " + window_);
        return true;
    }

    void key(const std::string& keys) { commandOutput(x_ + "key --delay 100 " + keys); }
    std::string title() { return commandOutput(x_ + "getwindowname " + window_); }

    // Polls the title until `done` holds of it (true) or `within` passes (false); the last title in `last`.
    bool waitForTitle(const std::function<bool(const std::string&)>& done, Clock::duration within, std::string& last) {
        return poll([&] { return done(last = title()) || !running(); }, within) && running();
    }
    // Waits until the title has not changed for `quiet`, within `within`: the live frames have
    // stopped. The last title in `last`.
    bool waitForQuietTitle(Clock::duration quiet, Clock::duration within, std::string& last) {
        last = title();
        auto since = Clock::now();
        return poll(
            [&] {
                const std::string now = title();
                if (now != last) {
                    last = now;
                    since = Clock::now();
                }
                return Clock::now() - since >= quiet;
            },
            within);
    }

    int screenshots() const {
        int n = 0;
        for (const auto& e : std::filesystem::directory_iterator(out_)) n += e.path().extension() == ".png";
        return n;
    }

    // Escape, then the exit status once the viewer has gone (-1 when it did not within 30 s).
    int quit() {
        key("Escape");
        poll([&] { return !running(); }, std::chrono::seconds(30));
        return status_.value_or(-1);
    }

    nlohmann::json report() const { return nlohmann::json::parse(readText(state_)); }
    std::string log() const { return readText(folder_ / "log.txt"); }

    static bool poll(const std::function<bool()>& done, Clock::duration within) {
        const auto until = Clock::now() + within;
        while (!done()) {
            if (Clock::now() > until) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return true;
    }

private:
    std::filesystem::path folder_, state_, out_;
    pid_t pid_ = -1;
    std::optional<int> status_;
    std::string x_, window_;
    std::optional<Watchdog> watchdog_;  // watches until the viewer is gone, the destructor's kill included
};


// The messages of a report, oldest first, as one text for failure output.
std::vector<std::string> messagesOf(const nlohmann::json& report) {
    std::vector<std::string> texts;
    for (const auto& m : report["messages"]) texts.push_back(m["text"].get<std::string>());
    return texts;
}

// The index of the first message, from `from` on, that contains `part`; -1 when none does.
int findMessage(const std::vector<std::string>& messages, const std::string& part, int from = 0) {
    for (int i = std::max(from, 0); i < static_cast<int>(messages.size()); ++i)
        if (messages[i].find(part) != std::string::npos) return i;
    return -1;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& l : lines) text += "  " + l + "\n";
    return text;
}

#define SKIP_UNLESS_EMULATED(usb) \
    if (!(usb).active()) LANDSITE_SKIP_OR_FAIL("not run under umockdev-wrapper (apt-get install umockdev)")
#define SKIP_UNLESS_XVFB()                                                \
    if (!onPath("xvfb-run") || !onPath("Xvfb") || !onPath("xdotool")) \
    LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run")

TEST(UvcCameraViewer, CTakesAFrameAndLTogglesLiveFrames) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    SKIP_UNLESS_XVFB();
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    EmulatedUvcCamera camera(usb.testbed(), stereoCamera(5), stereoPair);
    test::TempFolder folder;
    Viewer viewer(folder.path(), "usb:1d6b:0102");
    std::string why;
    ASSERT_TRUE(viewer.waitForWindow(why)) << why;

    std::string title;
    viewer.key("c");
    ASSERT_TRUE(viewer.waitForTitle([](const std::string& t) { return frameInTitle(t) == 1; }, std::chrono::seconds(30),
                                    title))
        << "C took no frame; title: " << title << "\n" << viewer.log();

    // Live: frames keep coming, each a newer one from the camera.
    viewer.key("l");
    ASSERT_TRUE(viewer.waitForTitle([](const std::string& t) { return frameInTitle(t) >= 4; },
                                    std::chrono::seconds(30), title))
        << "no live frames; title: " << title << "\n" << viewer.log();
    viewer.key("l");
    // The frame in flight when L came may still be shown; after it, none.
    ASSERT_TRUE(viewer.waitForQuietTitle(std::chrono::milliseconds(1500), std::chrono::seconds(20), title))
        << "live frames go on after the second L; title: " << title;
    const int last = frameInTitle(title);
    EXPECT_GE(last, 4);
    EXPECT_TRUE(viewer.running()) << viewer.log();

    ASSERT_EQ(viewer.quit(), 0) << viewer.log();
    const nlohmann::json report = viewer.report();
    const std::vector<std::string> messages = messagesOf(report);
    EXPECT_EQ(report["capture_source"], true);
    // Every frame the source gave was shown: the one C took, then the live ones up to the last.
    EXPECT_EQ(report["captured_frames"], last) << joined(messages);
    EXPECT_EQ(report["title"], "landsite \xE2\x80\x94 frame " + std::to_string(last));
    ASSERT_TRUE(report["scene"].is_object()) << joined(messages);
    EXPECT_EQ(report["scene"]["width"], 320) << "the scene is one view of the camera's 640x240 pair";
    EXPECT_EQ(report["scene"]["height"], 240);
    EXPECT_GT(report["scene"]["points"].get<int>(), 320 * 240 / 2) << "most of a textured pair matches";
    const int opened = findMessage(messages, "capture source: usb 1d6b:0102 (landsite Emulated stereo camera)");
    const int captured = findMessage(messages, "captured frame 1:", opened);
    const int on = findMessage(messages, "live capture on", captured);
    const int off = findMessage(messages, "live capture off", on);
    EXPECT_TRUE(opened >= 0 && captured > opened && on > captured && off > on) << joined(messages);
    EXPECT_EQ(findMessage(messages, "capture failed"), -1) << joined(messages);
    EXPECT_GT(camera.framesSent(), last);
}

// Unplugged while live, then plugged in again at `replug_address`: the viewer runs on, says the
// camera was unplugged, answers its keys, and C takes a frame from the camera that came back.
void unplugWhileLiveThenReplug(int replug_address) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    SKIP_UNLESS_XVFB();
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    std::optional<EmulatedUvcCamera> camera;
    camera.emplace(usb.testbed(), stereoCamera(5), stereoPair);
    test::TempFolder folder;
    // Declared after the cameras: the viewer (and its libusb) goes before they do, unless the
    // test unplugs one for good (the same address) while the viewer holds its dead handle.
    std::optional<EmulatedUvcCamera> replugged;
    Viewer viewer(folder.path(), "usb:1d6b:0102");
    std::string why;
    ASSERT_TRUE(viewer.waitForWindow(why)) << why;

    std::string title;
    viewer.key("l");
    ASSERT_TRUE(viewer.waitForTitle([](const std::string& t) { return frameInTitle(t) >= 2; },
                                    std::chrono::seconds(30), title))
        << "no live frames; title: " << title << "\n" << viewer.log();
    camera->unplug();
    // The live frames stop: a failed capture turns live mode off.
    ASSERT_TRUE(viewer.waitForQuietTitle(std::chrono::milliseconds(1500), std::chrono::seconds(20), title))
        << "live frames go on from an unplugged camera; title: " << title;
    const int before = frameInTitle(title);
    ASSERT_GE(before, 2);
    // The viewer is alive and answers: C looks for the camera again (it is not there), F12 writes
    // a screenshot.
    ASSERT_TRUE(viewer.running()) << viewer.log();
    viewer.key("c F12");
    EXPECT_TRUE(Viewer::poll([&] { return viewer.screenshots() == 1; }, std::chrono::seconds(20)))
        << "the window did not answer F12 after the unplug\n" << viewer.log();
    EXPECT_EQ(frameInTitle(viewer.title()), before) << "a frame from an unplugged camera";

    // At the same address the node must be answered by the new camera: the old one's handler goes.
    if (replug_address == 5) camera.reset();
    replugged.emplace(usb.testbed(), stereoCamera(replug_address), stereoPair);
    viewer.key("c");
    // The camera's source starts counting again: its first frame is frame 1.
    EXPECT_TRUE(viewer.waitForTitle([](const std::string& t) { return frameInTitle(t) == 1; },
                                    std::chrono::seconds(30), title))
        << "C took no frame from the replugged camera; title: " << title << "\n" << viewer.log();
    ASSERT_TRUE(viewer.running()) << viewer.log();

    ASSERT_EQ(viewer.quit(), 0) << viewer.log();
    const nlohmann::json report = viewer.report();
    const std::vector<std::string> messages = messagesOf(report);
    const int unplugged = findMessage(
        messages, "capture failed: the camera 1d6b:0102 was unplugged while streaming (live mode off");
    ASSERT_GE(unplugged, 0) << joined(messages);
    // C while unplugged: the camera is looked for again, and is not there.
    const int missing = findMessage(messages, "no USB camera 1d6b:0102 found", unplugged + 1);
    EXPECT_GT(missing, unplugged) << joined(messages);
    const int back = findMessage(messages, "captured frame 1:", std::max(missing, unplugged) + 1);
    EXPECT_GT(back, unplugged) << joined(messages);
    EXPECT_EQ(report["capture_source"], true) << "the source opened again is kept";
    EXPECT_EQ(report["captured_frames"], before + 1) << "the live frames, then the replugged camera's one";
    EXPECT_EQ(report["title"], "landsite \xE2\x80\x94 frame 1");
    ASSERT_TRUE(report["scene"].is_object()) << joined(messages);
    EXPECT_EQ(report["scene"]["width"], 320);
    EXPECT_EQ(report["scene"]["height"], 240);
    EXPECT_EQ(report["screenshots"].size(), 1u);
    EXPECT_GE(replugged->framesSent(), 1);
}

// At the next address, as the kernel numbers a device plugged in again.
TEST(UvcCameraViewer, UnpluggedWhileLiveTheViewerRunsOnAndTakesAFrameOnceReplugged) { unplugWhileLiveThenReplug(6); }

// At the same address: the node the viewer's dead handle was opened on answers again, for the new camera.
TEST(UvcCameraViewer, UnpluggedWhileLiveTheViewerTakesAFrameOnceRepluggedAtTheSameAddress) {
    unplugWhileLiveThenReplug(5);
}

}  // namespace
}  // namespace landsite
