// The viewer in a real window: `landsite view` under Xvfb, driven with xdotool (keys, a click, a
// drag, the wheel), checked through its --report-state JSON and its own screenshots' pixels.
// Skips only when xvfb-run or xdotool is not installed.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "landsite/core/Units.h"
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestScene.h"
#include "common/Shell.h"
#include "common/SkipOrFail.h"
#include "landsite/io/DataSet.h"
#include "landsite/render/ColorMap.h"

namespace landsite {
namespace {

using test::onPath;
using test::readText;

const std::filesystem::path kLandsite = std::filesystem::path(LANDSITE_BINARY_DIR) / "landsite";

// Runs a shell command; returns its exit status (or -1 when it did not exit normally).
int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}


// The mean colour of a 9 x 9 patch at the image's centre, as (r, g, b).
cv::Vec3d centreColour(const std::filesystem::path& png) {
    const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
    if (image.empty()) return {-1, -1, -1};
    const cv::Rect patch(image.cols / 2 - 4, image.rows / 2 - 4, 9, 9);
    const cv::Scalar bgr = cv::mean(image(patch));
    return {bgr[2], bgr[1], bgr[0]};
}

// The start of a driving script: the viewer on $SCENE (the ramp) in a 1000 x 700 window that
// reports to $STATE, focused once the scene is on show ($wid), its process $pid.
const char* const kOpenTheRampWindow = R"SH("$LANDSITE" view "$SCENE" --grid 5x5 --size 1000x700 --output-dir "$OUT" --report-state "$STATE" &
pid=$!
wid=$(timeout 60 xdotool search --sync --name 'ramp\.ppm$' | head -n 1)
[ -n "$wid" ] || { echo "the window never showed the loaded scene" >&2; kill $pid; exit 3; }
xdotool windowfocus "$wid"; sleep 0.3
)SH";

// The start of a driving script for the path field: an empty 900 x 600 viewer reporting to $STATE,
// focused ($wid), its process $pid.
const char* const kOpenAnEmptyWindow = R"SH("$LANDSITE" view --grid 5x5 --size 900x600 --output-dir "$OUT" --report-state "$STATE" &
pid=$!
wid=$(timeout 60 xdotool search --sync --name '^landsite$' | head -n 1)
[ -n "$wid" ] || { echo "no window" >&2; kill $pid; exit 3; }
xdotool windowfocus "$wid"; sleep 0.5
)SH";

// The end of a driving script: Escape, then the viewer's exit status once it has written $STATE.
const char* const kQuitAndWait = R"SH(xdotool key Escape
for i in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
wait $pid
)SH";

class ViewerWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        scene = folder / "ramp.ppm";
        writeDataSet(test::makeRampScene(), scene);
        out = folder / "out";
        std::filesystem::create_directory(out);
    }
    // Runs a driving script in its own xvfb-run, in the test's folder, with LANDSITE, SCENE, OUT
    // and STATE set (and `more_env`, " NAME=value ..."); its output goes to log.txt. Returns its
    // exit status.
    int runDriveScript(const std::filesystem::path& script, const std::filesystem::path& state,
                       const std::string& more_env = "") const {
        return run("cd " + test::shellQuoted(folder.path()) + " && LANDSITE=" + test::shellQuoted(kLandsite) + " SCENE=" + test::shellQuoted(scene) +
                   " OUT=" + test::shellQuoted(out) + " STATE=" + test::shellQuoted(state) + more_env +
                   " timeout 150 xvfb-run -a -s '-screen 0 1280x1024x24' sh " + test::shellQuoted(script) + " > " +
                   test::shellQuoted(folder / "log.txt") + " 2>&1");
    }
    test::TempFolder folder;
    std::filesystem::path scene, out;
};

TEST_F(ViewerWindowTest, KeysClickDragAndWheelUnderXvfb) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;

    const auto state = folder / "state.json";
    const auto script = folder / "drive.sh";
    // Everything that talks to the X server runs inside the one xvfb-run. The window is
    // 1000 x 700; once the panel is hidden (Tab) the view's centre is the window's, where the
    // home pose puts the middle of the cloud: cell (2, 2) of the 5 x 5 grid.
    std::ofstream(script) << R"SH(set -u
shots() { ls "$OUT"/*.png 2>/dev/null | wc -l; }
wait_shots() { for i in $(seq 100); do [ "$(shots)" -ge "$1" ] && return 0; sleep 0.1; done; echo "no screenshot $1" >&2; return 1; }
)SH" << kOpenTheRampWindow << R"SH(xdotool key --delay 120 3 F1; sleep 0.3
xdotool key F12; wait_shots 1
xdotool key F3; sleep 0.3
xdotool key F12; wait_shots 2
xdotool key --delay 120 t Tab; sleep 0.3
xdotool mousemove --window "$wid" 500 350; sleep 0.3
xdotool click 1; sleep 0.3
xdotool key F12; wait_shots 3
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4; do xdotool mousemove_relative -- 25 0; sleep 0.05; done
sleep 0.1; xdotool mouseup 1; sleep 0.2
xdotool click 4; sleep 0.3
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state);
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    ASSERT_TRUE(std::filesystem::exists(state)) << log;

    const nlohmann::json report = nlohmann::json::parse(readText(state));
    const nlohmann::json& view = report["view"];
    EXPECT_EQ(view["mode"], "3d");                                    // key 3
    EXPECT_EQ(view["color"], "threshold");                            // F1, then F3
    EXPECT_EQ(view["sticky_selection"], false);                       // T
    EXPECT_EQ(report["panel_visible"], false);                        // Tab
    EXPECT_EQ(view["selection"], nlohmann::json::parse("[[2, 2]]"));  // the click
    EXPECT_EQ(view["last_selected"], nlohmann::json::parse("[2, 2]"));
    EXPECT_NE(report["title"].get<std::string>().find("cell (2, 2): slope"), std::string::npos) << report["title"];
    EXPECT_NE(report["title"].get<std::string>().find(", safe"), std::string::npos) << report["title"];
    EXPECT_EQ(report["analysis"]["rows"], 5);
    // The left drag of 100 pixels to the right turned yaw by -50 degrees (half a degree a pixel)
    // and was not taken for a click; the wheel notch brought the cloud nearer.
    EXPECT_NEAR(view["camera"]["yaw"].get<double>(), -50.0, 1.0);
    EXPECT_NEAR(view["camera"]["pitch"].get<double>(), 0.0, 1.0);
    EXPECT_LT(view["camera"]["z"].get<double>(), view["home"]["z"].get<double>());
    EXPECT_NEAR(view["camera"]["z"].get<double>(), 0.9 * view["home"]["z"].get<double>(), 0.02);

    // The screenshots: F1 colours the flat middle cell by slope (viridis' dark purple end), F3
    // by verdict (safe: blue), and once clicked it is drawn white.
    const auto shots = report["screenshots"];
    ASSERT_EQ(shots.size(), 3u) << log;
    for (const auto& shot : shots) EXPECT_EQ(std::filesystem::path(shot.get<std::string>()).parent_path(), out);
    const cv::Vec3d slope = centreColour(shots[0].get<std::string>());
    const cv::Vec3d verdict = centreColour(shots[1].get<std::string>());
    const cv::Vec3d selected = centreColour(shots[2].get<std::string>());
    // Within a few levels of the renderer's colours: nothing is lit or blended over a plane seen
    // face on (sRGB levels: 0.16 * 255 = 41 and so on).
    const Rgba low = viridis(0.0);  // the flat cell's slope (0.1 degrees) is at the bottom of the bar
    const double low_end[3] = {low.r * 255.0, low.g * 255.0, low.b * 255.0};
    const auto expect_colour = [](const cv::Vec3d& got, double r, double g, double b, const char* what) {
        EXPECT_NEAR(got[0], r, 12) << what << " " << got;
        EXPECT_NEAR(got[1], g, 12) << what << " " << got;
        EXPECT_NEAR(got[2], b, 12) << what << " " << got;
    };
    expect_colour(slope, low_end[0], low_end[1], low_end[2], "F1, slope");
    expect_colour(verdict, kSafeColor.r * 255, kSafeColor.g * 255, kSafeColor.b * 255, "F3, safe");
    expect_colour(selected, kSelectedColor.r * 255, kSelectedColor.g * 255, kSelectedColor.b * 255, "selected");
    // The panel was hidden for the third: it is the whole window wide.
    EXPECT_EQ(cv::imread(shots[2].get<std::string>()).cols, 1000);
    EXPECT_LT(cv::imread(shots[0].get<std::string>()).cols, 1000);
}

// The input handlers each reach what they drive: the wheel zooms over the view but not over the
// panel, a right drag pans, a held key keeps turning, O saves, B and H toggle, Escape quits.
TEST_F(ViewerWindowTest, InputReachesWhatItDrivesAndTheWheelZoomsOnlyOverTheView) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    const auto state = folder / "input.json";
    const auto script = folder / "input.sh";
    // The window is 1000 x 700 with the panel (360 wide) on the left: (100, 600) is over the
    // panel, (680, 350) the view's middle.
    std::ofstream(script) << R"SH(set -u
saved() { ls "$OUT"/*.ppm 2>/dev/null | wc -l; }
)SH" << kOpenTheRampWindow << R"SH(xdotool key 3; sleep 0.3
xdotool mousemove --window "$wid" 100 600; sleep 0.3
xdotool click 4; sleep 0.3
xdotool mousemove --window "$wid" 680 350; sleep 0.3
xdotool click 4; sleep 0.3
xdotool click 4; sleep 0.3
xdotool mousedown 3; sleep 0.1
for i in 1 2 3 4; do xdotool mousemove_relative -- 25 0; sleep 0.05; done
sleep 0.1; xdotool mouseup 3; sleep 0.2
xdotool keydown a; sleep 1.2; xdotool keyup a; sleep 0.2
xdotool key o
for i in $(seq 100); do [ "$(saved)" -ge 1 ] && break; sleep 0.1; done
xdotool key --delay 150 b h; sleep 0.3
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state);
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;  // Escape quit
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    const nlohmann::json& view = report["view"];
    const double home_z = view["home"]["z"].get<double>();
    const double z = view["camera"]["z"].get<double>();
    // Two notches over the view, each 10% nearer; the one over the panel scrolled the panel.
    EXPECT_NEAR(z, 0.81 * home_z, 0.02 * home_z);
    // The right drag of 100 pixels moved the points under the cursor with it: 100 of the view's
    // 700 pixels of height at the pivot's distance. It was no click: nothing was selected.
    const double fov = radians(view["camera"]["fov_deg"].get<double>());
    EXPECT_NEAR(view["camera"]["x"].get<double>(), 100.0 / 700 * 2 * z * std::tan(fov / 2), 0.05 * z);
    EXPECT_TRUE(view["selection"].empty()) << view["selection"];
    // A is 3 degrees of yaw a press; held 1.2 s it repeated at 20 steps a second after 0.3 s.
    EXPECT_GT(std::abs(view["camera"]["yaw"].get<double>()), 20.0) << view["camera"];
    EXPECT_EQ(view["show_planes"], false);  // B
    EXPECT_EQ(view["show_help"], true);     // H
    ASSERT_EQ(report["saved"].size(), 1u) << log;  // O
    const std::filesystem::path saved = report["saved"][0].get<std::string>();
    EXPECT_EQ(saved.parent_path(), out);
    EXPECT_TRUE(std::filesystem::exists(saved));
}

// In 2D (the start) the wheel zooms the image about the cursor and a left drag pans it; the 3D
// camera stays at home, and the drag is no click.
TEST_F(ViewerWindowTest, TheWheelAndADragIn2DZoomAndPanTheImageNotTheCamera) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    const auto state = folder / "zoom.json";
    const auto script = folder / "zoom.sh";
    // The view is the window right of the 360-wide panel, 640 x 700: the 200 x 150 image fits it
    // at 640 x 480 from (360, 110), its centre at (680, 350). The wheel goes at (520, 230).
    std::ofstream(script) << R"SH(set -u
)SH" << kOpenTheRampWindow << R"SH(xdotool mousemove --window "$wid" 520 230; sleep 0.3
xdotool click 4; sleep 0.3
xdotool click 4; sleep 0.3
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4; do xdotool mousemove_relative -- 25 0; sleep 0.05; done
sleep 0.1; xdotool mouseup 1; sleep 0.2
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state);
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    const nlohmann::json& view = report["view"];
    EXPECT_EQ(view["mode"], "2d");
    // Two notches of 1.25. Kept under the cursor, the image's centre moved from (680, 350) away
    // from (520, 230) by 0.5625 of the offset: (+90, +67.5), 0.140625 of the fitted 640 x 480; the
    // drag of 100 pixels right added 100 / 640.
    EXPECT_NEAR(view["image"]["zoom"].get<double>(), 1.5625, 1e-4);
    EXPECT_NEAR(view["image"]["pan_x"].get<double>(), 0.140625 + 100.0 / 640, 2e-3);
    EXPECT_NEAR(view["image"]["pan_y"].get<double>(), 0.140625, 2e-3);
    // The 3D camera did not move, and nothing was selected.
    for (const char* axis : {"x", "y", "z", "roll", "pitch", "yaw"})
        EXPECT_DOUBLE_EQ(view["camera"][axis].get<double>(), view["home"][axis].get<double>()) << axis;
    EXPECT_TRUE(view["selection"].empty()) << view["selection"];
}

// Issue 10: the panel's vehicle radius changes the sites. An obstacle field where the default
// 0.5 m vehicle has no site but a 0.25 m one has: a first run finds the slider (--report-state's
// panel_items), a second Ctrl+clicks it, types 0.25 and Enter, and the analysis follows.
TEST_F(ViewerWindowTest, ThePanelsVehicleRadiusChangesTheSites) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    scene = folder / "field.ppm";
    ASSERT_EQ(run(test::shellQuoted(kLandsite) + " synth --scene obstacles --height 2.44 --seed 2 --out " + test::shellQuoted(scene) +
                  " > /dev/null 2>&1"),
              0);
    const char* const kOpenTheField = R"SH("$LANDSITE" view "$SCENE" --size 1000x900 --output-dir "$OUT" --report-state "$STATE" &
pid=$!
wid=$(timeout 60 xdotool search --sync --name 'field\.ppm$' | head -n 1)
[ -n "$wid" ] || { echo "the window never showed the field" >&2; kill $pid; exit 3; }
xdotool windowfocus "$wid"; sleep 1.5
)SH";
    const auto before = folder / "before.json";
    const auto look = folder / "look.sh";
    std::ofstream(look) << "set -u\n" << kOpenTheField << kQuitAndWait;
    ASSERT_EQ(runDriveScript(look, before), 0) << readText(folder / "log.txt");
    const nlohmann::json first = nlohmann::json::parse(readText(before));
    ASSERT_EQ(first["analysis"]["sites"], 0) << "the default vehicle has no site here";
    const nlohmann::json& slider = first["panel_items"]["vehicle_radius"];
    ASSERT_TRUE(slider.is_object()) << first["panel_items"];
    const int x = static_cast<int>(0.5 * (slider["x0"].get<double>() + slider["x1"].get<double>()));
    const int y = static_cast<int>(0.5 * (slider["y0"].get<double>() + slider["y1"].get<double>()));

    const auto after = folder / "after.json";
    const auto drive = folder / "radius.sh";
    std::ofstream(drive) << "set -u\n" << kOpenTheField << "xdotool mousemove --window \"$wid\" " << x << " " << y
                         << R"SH(; sleep 0.3
xdotool keydown ctrl; sleep 0.1; xdotool click 1; sleep 0.1; xdotool keyup ctrl; sleep 0.3
xdotool key ctrl+a; sleep 0.1
xdotool type --delay 80 0.25; sleep 0.1
xdotool key Return; sleep 3
)SH" << kQuitAndWait;
    ASSERT_EQ(runDriveScript(drive, after), 0) << readText(folder / "log.txt");
    const nlohmann::json second = nlohmann::json::parse(readText(after));
    EXPECT_DOUBLE_EQ(second["analysis"]["vehicle_radius_m"].get<double>(), 0.25) << readText(folder / "log.txt");
    EXPECT_GT(second["analysis"]["sites"].get<int>(), 0);
}

// Files dropped on an empty window: the first opens (its name in the title), and the window says
// the others were left.
TEST_F(ViewerWindowTest, AFileDroppedOnTheWindowOpens) {
#ifndef LANDSITE_XDND_DROP
    LANDSITE_SKIP_OR_FAIL("built without X11's headers: no xdnd-drop helper to drop files with");
#else
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    const auto other = folder / "other.ppm";
    writeDataSet(test::makeRampScene(), other);
    const auto state = folder / "drop.json";
    const auto script = folder / "drop.sh";
    std::ofstream(script) << R"SH(set -u
"$LANDSITE" view --grid 5x5 --size 900x600 --output-dir "$OUT" --report-state "$STATE" &
pid=$!
wid=$(timeout 60 xdotool search --sync --name '^landsite$' | head -n 1)
[ -n "$wid" ] || { echo "no window" >&2; kill $pid; exit 3; }
sleep 0.5
"$DROP" "$wid" "$SCENE" "$OTHER" || { kill $pid; exit 4; }
timeout 60 xdotool search --sync --name 'ramp\.ppm$' > /dev/null || { echo "the dropped scene never loaded" >&2; kill $pid; exit 5; }
xdotool windowfocus "$wid"; sleep 0.3
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state, " DROP=" + test::shellQuoted(LANDSITE_XDND_DROP) + " OTHER=" + test::shellQuoted(other));
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    EXPECT_EQ(report["scene"]["path"], scene.string());
    EXPECT_EQ(report["analysis"]["rows"], 5);
    bool said_first = false;
    for (const auto& m : report["messages"])
        said_first |= m["text"] == "opening the first of the 2 files dropped";
    EXPECT_TRUE(said_first) << report["messages"].dump(2);
#endif
}

TEST_F(ViewerWindowTest, KeyIOpensTheTypedPathAndABadFileKeepsTheScene) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    const auto broken = folder / "broken.ppm";
    std::ofstream(broken) << "P6\n#pointcount=2\n#1 2 3 4 5 6 7 8 9\n";
    const auto state = folder / "state.json";
    const auto script = folder / "open.sh";
    // An empty window; I focuses the path field (the 'i' must not be typed into it), a good scene
    // is opened, then a broken file, which must leave the good one on show. ImGui 1.86 reads keys
    // as held or not once a frame, so the keys meant for ImGui (Return, Ctrl+A) are held a while.
    std::ofstream(script) << R"SH(set -u
hold() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; }
)SH" << kOpenAnEmptyWindow << R"SH(xdotool key i; sleep 0.4
xdotool type --delay 5 "$SCENE"; sleep 0.2
hold Return
timeout 60 xdotool search --sync --name 'ramp\.ppm$' > /dev/null || { echo "the scene never loaded" >&2; kill $pid; exit 4; }
xdotool key i; sleep 0.4
hold ctrl+a; sleep 0.1
xdotool type --delay 5 "$BROKEN"; sleep 0.2
hold Return; sleep 1.5
xdotool key Escape; sleep 0.3
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state, " BROKEN=" + test::shellQuoted(broken));
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    EXPECT_EQ(report["scene"]["path"], scene.string());
    EXPECT_EQ(report["title"], "landsite \xE2\x80\x94 ramp.ppm");
    bool said_why = false;
    for (const auto& m : report["messages"])
        said_why |= m["error"].get<bool>() &&
                    m["text"].get<std::string>().find("could not open " + broken.string()) != std::string::npos;
    EXPECT_TRUE(said_why) << report["messages"].dump(2);
}

// Issue 10, item 7: a quick Enter (down and up between two frames) opens the typed path, and the
// path typed after a first open replaces the old one instead of being appended to it.
TEST_F(ViewerWindowTest, AQuickEnterOpensAndTheNextPathReplacesTheLast) {
    if (!onPath("xvfb-run") || !onPath("xdotool") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run, Xvfb or xdotool is not installed: the real-window test cannot run");
    const auto second = folder / "second.ppm";
    std::filesystem::copy_file(scene, second);
    const auto state = folder / "state.json";
    const auto script = folder / "quick.sh";
    std::ofstream(script) << R"SH(set -u
)SH" << kOpenAnEmptyWindow << R"SH(xdotool key i; sleep 0.4
xdotool type --delay 5 "$SCENE"; sleep 0.2
xdotool key Return
timeout 60 xdotool search --sync --name 'ramp\.ppm$' > /dev/null || { echo "a quick Enter did not open it" >&2; kill $pid; exit 4; }
xdotool key i; sleep 0.4
xdotool type --delay 5 "$SECOND"; sleep 0.2
xdotool key Return
timeout 60 xdotool search --sync --name 'second\.ppm$' > /dev/null || { echo "the second path did not open" >&2; kill $pid; exit 5; }
xdotool key Escape; sleep 0.3
)SH" << kQuitAndWait;
    const int status = runDriveScript(script, state, " SECOND=" + test::shellQuoted(second));
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    EXPECT_EQ(report["scene"]["path"], second.string());
}

TEST_F(ViewerWindowTest, ExitAfterFramesReportsTheStartingState) {
    if (!onPath("xvfb-run") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run or Xvfb is not installed: the real-window test cannot run");
    const auto state = folder / "start.json";
    const int status = run("timeout 90 xvfb-run -a -s '-screen 0 1280x1024x24' " + test::shellQuoted(kLandsite) + " view " +
                           test::shellQuoted(scene) + " --grid 5x5 --max-slope 30 --size 900x600 --max-points 1234 --exit-after-frames 3" +
                           " --report-state " + test::shellQuoted(state) + " > " + test::shellQuoted(folder / "log.txt") + " 2>&1");
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    EXPECT_EQ(report["format"], "landsite.viewer-state/1");
    EXPECT_EQ(report["view"]["mode"], "2d");  // as the thesis starts
    EXPECT_EQ(report["view"]["color"], "threshold");
    EXPECT_EQ(report["view"]["sticky_selection"], true);
    EXPECT_TRUE(report["view"]["last_selected"].is_null());
    EXPECT_EQ(report["scene"]["points"], test::makeRampScene().points.size());
    EXPECT_EQ(report["analysis"]["rows"], 5);
    EXPECT_EQ(report["analysis"]["max_slope_deg"], 30.0);  // the flag reached the analysis
    EXPECT_GT(report["analysis"]["safe"].get<int>(), 0);
    EXPECT_GT(report["analysis"]["unsafe"].get<int>(), 0);
    EXPECT_GE(report["frames"].get<int>(), 3);
    EXPECT_EQ(report["window"]["width"], 900);
    EXPECT_EQ(report["max_points"], 1234);  // the flag wins over the software-GL budget
    // The home pose frames the cloud: pivot at its middle (about 5 m down), the camera there.
    EXPECT_GT(report["view"]["home"]["z"].get<double>(), 0.0);
    EXPECT_NEAR(report["view"]["home"]["pivot"][2].get<double>(), 4.5, 0.6);
    EXPECT_EQ(report["view"]["camera"], report["view"]["home"]);
    EXPECT_EQ(report["title"], "landsite \xE2\x80\x94 ramp.ppm");
}

// Issue 10, item 8: the panel is drawn by ImGui only when it changes; on other frames its pixels
// are copied from the last drawing (PanelLayer), which on a software GL saves a sixth of a 2D frame.
TEST_F(ViewerWindowTest, ThePanelIsDrawnAgainOnlyWhenItChanges) {
    if (!onPath("xvfb-run") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run or Xvfb is not installed: the real-window test cannot run");
    const auto state = folder / "panel.json";
    const int status = run("timeout 90 xvfb-run -a -s '-screen 0 1280x1024x24' " + test::shellQuoted(kLandsite) + " view " +
                           test::shellQuoted(scene) + " --size 900x600 --no-vsync --exit-after-frames 40" +
                           " --report-state " + test::shellQuoted(state) + " > " + test::shellQuoted(folder / "log.txt") + " 2>&1");
    ASSERT_EQ(status, 0) << readText(folder / "log.txt");
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    const int frames = report["frames"].get<int>();
    const int redraws = report["panel_layer"]["redraws"].get<int>();
    const int reuses = report["panel_layer"]["reuses"].get<int>();
    ASSERT_GE(frames, 40);
    EXPECT_GE(redraws, 1);
    // Loading and the first analysis change the panel; 40 frames of a still scene do not.
    EXPECT_GE(reuses, frames / 2) << redraws << " redraws in " << frames << " frames";
    EXPECT_LE(redraws + reuses, frames);
}

TEST_F(ViewerWindowTest, AMissingSourceIsReportedAndSoftwareGlGetsAPointBudget) {
    if (!onPath("xvfb-run") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run or Xvfb is not installed: the real-window test cannot run");
    const auto state = folder / "source.json";
    const auto missing = folder / "no-such-folder";
    const int status = run("timeout 90 xvfb-run -a -s '-screen 0 1280x1024x24' " + test::shellQuoted(kLandsite) + " view " +
                           test::shellQuoted(scene) + " --source replay:" + test::shellQuoted(missing) + " --size 900x600" +
                           " --exit-after-frames 3 --report-state " + test::shellQuoted(state) + " > " +
                           test::shellQuoted(folder / "log.txt") + " 2>&1");
    const std::string log = readText(folder / "log.txt");
    ASSERT_EQ(status, 0) << log;  // a source that cannot be opened is not fatal
    const nlohmann::json report = nlohmann::json::parse(readText(state));
    EXPECT_EQ(report["capture_source"], false);
    EXPECT_EQ(report["scene"]["points"], test::makeRampScene().points.size());
    bool said_why = false, said_budget = false;
    for (const auto& m : report["messages"]) {
        const std::string text = m["text"].get<std::string>();
        said_why |= m["error"].get<bool>() && text.find("not available") != std::string::npos &&
                    text.find("no-such-folder") != std::string::npos;
        said_budget |= text.find("software GL") != std::string::npos;
    }
    EXPECT_TRUE(said_why) << report["messages"].dump(2);
    // Xvfb's GL is Mesa's llvmpipe (or softpipe): the budget applies since --max-points is not given.
    EXPECT_TRUE(said_budget) << report["messages"].dump(2);
    EXPECT_EQ(report["max_points"], 150000);
}

// Issue 13, item 11: a malformed scene with --exit-after-frames once ended with status 0 and no
// word; the window shows the reason, and so does the exit, in one line.
TEST_F(ViewerWindowTest, ANamedSceneThatDoesNotOpenEndsWithItsReason) {
    if (!onPath("xvfb-run") || !onPath("Xvfb"))
        LANDSITE_SKIP_OR_FAIL("xvfb-run or Xvfb is not installed: the real-window test cannot run");
    const auto bad = folder / "bad.ppm";
    std::ofstream(bad) << "P6\n#time=1\n#pointcount=x\n";
    const auto state = folder / "bad.json";
    const int status = run("timeout 90 xvfb-run -a -s '-screen 0 1280x1024x24' " + test::shellQuoted(kLandsite) + " view " +
                           test::shellQuoted(bad) + " --size 600x400 --exit-after-frames 2 --report-state " + test::shellQuoted(state) +
                           " > /dev/null 2> " + test::shellQuoted(folder / "err.txt"));
    const std::string message = readText(folder / "err.txt");
    EXPECT_EQ(status, 1) << message;
    EXPECT_EQ(message.rfind("landsite: error: could not open " + bad.string(), 0), 0u) << message;
    EXPECT_NE(message.find("line 3: expected an integer"), std::string::npos) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_TRUE(nlohmann::json::parse(readText(state))["scene"].is_null());  // the state is still written
}

TEST_F(ViewerWindowTest, WithoutADisplayItFailsWithOneLine) {
    ASSERT_TRUE(std::filesystem::exists(kLandsite)) << kLandsite;
    const auto err = folder / "err.txt";
    const int status = run("env -u DISPLAY -u WAYLAND_DISPLAY " + test::shellQuoted(kLandsite) + " view " + test::shellQuoted(scene) +
                           " > /dev/null 2> " + test::shellQuoted(err));
    EXPECT_EQ(status, 1);
    const std::string message = readText(err);
    EXPECT_EQ(message.rfind("landsite: error: no display", 0), 0u) << message;
    EXPECT_NE(message.find("landsite render"), std::string::npos) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
}

}  // namespace
}  // namespace landsite
