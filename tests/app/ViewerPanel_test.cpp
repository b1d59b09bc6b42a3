// The panel as a whole in a headless ImGui frame (hidden, shown, its width kept in the state),
// and its heading's progress bar text and sweep.
#include "ViewerPanel.h"

#include <gtest/gtest.h>

#include "PanelUnderTest.h"

namespace landsite::app {
namespace {

TEST(ViewerPanel, TheProgressBarNamesTheStageAndSweepsEachOneAndAHalfSeconds) {
    ViewerSession::LoadProgress progress;
    progress.path = "/data/ramp.ppm";
    progress.seconds = 0.84;
    EXPECT_EQ(progressBarText(progress), "reading ramp.ppm  0.8 s");
    progress.analysing = true;
    EXPECT_EQ(progressBarText(progress), "analysing ramp.ppm  0.8 s");
    EXPECT_FLOAT_EQ(progressBarSweep(0), 0.0f);
    EXPECT_FLOAT_EQ(progressBarSweep(0.75), 0.5f);
    EXPECT_FLOAT_EQ(progressBarSweep(1.5), 0.0f);
    EXPECT_FLOAT_EQ(progressBarSweep(2.625), 0.75f);
}

TEST(ViewerPanel, AHiddenPanelDrawsNothing) {
    test::PanelUnderTest ui;
    ui.panel.visible = false;
    ui.imgui.frame([&] { drawPanel(ui.session, ui.panel, FrameStats{}, 700); });
    EXPECT_EQ(test::HeadlessImGui::drawnWindow("landsite##panel"), nullptr);
}

TEST(ViewerPanel, TheShownPanelIsTheWindowsHeightAtItsWidthAndRequestsNothingUnasked) {
    test::PanelUnderTest ui;  // a 1000 x 700 display
    ui.panel.width = 1200;    // over the panel's 900 at most
    ui.imgui.frame([&] { ui.requests = drawPanel(ui.session, ui.panel, FrameStats{}, 700); });
    const ImGuiWindow* window = test::HeadlessImGui::drawnWindow("landsite##panel");
    ASSERT_NE(window, nullptr);
    EXPECT_FLOAT_EQ(window->Pos.x, 0);
    EXPECT_FLOAT_EQ(window->Size.y, 700);
    EXPECT_FLOAT_EQ(ui.panel.width, 900) << "the width the window took is kept";
    EXPECT_FALSE(ui.requests.screenshot);
    EXPECT_FALSE(ui.requests.capture);
    EXPECT_FALSE(ui.requests.reset_view);
}

}  // namespace
}  // namespace landsite::app
