// The Messages section's order and length, what the line over the view shows when, and its
// progress text.
#include "PanelMessages.h"

#include <gtest/gtest.h>

#include "PanelUnderTest.h"

namespace landsite::app {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

StatusMessage message(const std::string& text, steady_clock::time_point when, bool error = false) {
    StatusMessage m;
    m.text = text;
    m.when = when;
    m.error = error;
    return m;
}

TEST(PanelMessages, TheSectionShowsTheNewestTwelveNewestFirst) {
    const auto now = steady_clock::now();
    std::vector<StatusMessage> messages;
    for (int k = 0; k < 15; ++k) messages.push_back(message(std::to_string(k), now));
    const auto newest = newestMessages(messages);
    ASSERT_EQ(newest.size(), 12u);
    EXPECT_EQ(newest.front()->text, "14");
    EXPECT_EQ(newest.back()->text, "3");
    EXPECT_EQ(newestMessages(messages, 2).size(), 2u);
    EXPECT_TRUE(newestMessages({}).empty());
}

TEST(PanelMessages, TheLineOverTheViewShowsProgressThenAFreshMessageThenTheHint) {
    const auto now = steady_clock::now();
    const std::vector<StatusMessage> fresh = {message("saved", now - milliseconds(4900))};
    const std::vector<StatusMessage> old = {message("saved", now - milliseconds(5100))};
    EXPECT_EQ(statusLineShown(true, fresh, true, now), StatusLine::Progress);
    EXPECT_EQ(statusLineShown(false, fresh, true, now), StatusLine::Message);
    EXPECT_EQ(statusLineShown(false, old, true, now), StatusLine::State) << "the scene's state stays";
    EXPECT_EQ(statusLineShown(false, old, false, now), StatusLine::OpenHint);
    EXPECT_EQ(statusLineShown(false, {}, false, now), StatusLine::OpenHint);
    EXPECT_EQ(statusLineShown(false, {}, true, now), StatusLine::State);
}

TEST(PanelMessages, TheProgressLineNamesTheFileItsSizeAndTheTime) {
    ViewerSession::LoadProgress progress;
    progress.path = "/data/scenes/ramp.ppm";
    progress.bytes = 1'234'567;
    progress.seconds = 0.84;
    EXPECT_EQ(progressLine(progress), "Reading ramp.ppm (1.2 MB)\xE2\x80\xA6 0.8 s");
    progress.analysing = true;
    EXPECT_EQ(progressLine(progress).rfind("Analysing ramp.ppm (", 0), 0u);
}

TEST(PanelMessages, AnEmptyWindowShowsTheHintOverTheView) {
    test::PanelUnderTest ui;
    StatusOverlay shown;
    for (int frame = 0; frame < 2; ++frame)  // the second, with the size fitted to the text
        ui.imgui.frame([&] { shown = drawStatusOverlay(ui.session, 360, 640, 700); });
    const ImGuiWindow* window = test::HeadlessImGui::drawnWindow("##status");
    ASSERT_NE(window, nullptr);
    EXPECT_LE(window->Pos.y + window->Size.y, 700.0f);
    EXPECT_EQ(shown.text.rfind("Open a data set", 0), 0u) << shown.text;
    // The rectangle it reports, which the legend keeps out of, is the window's, inside the view.
    EXPECT_EQ(shown.rect.x0, window->Pos.x);
    EXPECT_EQ(shown.rect.y1, window->Pos.y + window->Size.y);
    EXPECT_GE(shown.rect.x0, 360.0f);
    EXPECT_LE(shown.rect.x1, 1000.0f);
    EXPECT_GT(shown.rect.y1 - shown.rect.y0, 10.0f);
}

// Issue 10, item 6: what the persistent status line says of an open scene.
TEST(PanelMessages, TheStatusBarGivesTheSceneCountsSitesGroundAndHelp) {
    EXPECT_EQ(statusBarText("ramp.ppm", nullptr), "ramp.ppm  |  analysing\xE2\x80\xA6  |  H: help");
    GridAnalysis a;
    a.cells.resize(4);
    a.cells[0].verdict = a.cells[1].verdict = Verdict::Safe;
    a.cells[2].verdict = Verdict::Unsafe;
    a.cells[3].verdict = Verdict::Unknown;
    a.sites.resize(1);
    a.ground.valid = true;
    a.ground.camera_tilt_deg = 2.14;
    a.ground_support = 0.913;
    a.warnings = {"the ground found is 57 degrees off", "--disparity-noise is low"};
    EXPECT_EQ(statusBarText("ramp.ppm", &a),
              "ramp.ppm  |  4 cells: 2 safe, 1 unsafe, 1 unknown  |  1 site  |  ground tilted 2.1\xC2\xB0 from the "
              "camera axis, 91 % of the points  |  2 warnings (Messages)  |  H: help");
    a.ground.valid = false;
    a.warnings.clear();
    a.sites.clear();
    EXPECT_EQ(statusBarText("ramp.ppm", &a),
              "ramp.ppm  |  4 cells: 2 safe, 1 unsafe, 1 unknown  |  0 sites  |  no ground found  |  H: help");
    a.nearest_miss = NearestMiss{};
    EXPECT_NE(statusBarText("ramp.ppm", &a).find("0 sites (F5 shows why)"), std::string::npos);
}

}  // namespace
}  // namespace landsite::app
