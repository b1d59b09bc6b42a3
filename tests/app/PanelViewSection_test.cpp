// The View section: the colour modes' labels with their keys, the point budget's format, and the
// section in a headless ImGui frame.
#include "PanelViewSection.h"

#include <string>

#include <gtest/gtest.h>

#include "HeadlessImGui.h"
#include "common/TempFolder.h"

namespace landsite::app {
namespace {

TEST(PanelViewSection, EachColourModeIsLabelledWithItsKey) {
    EXPECT_STREQ(colorModeLabel(ColorMode::Slope), "Slope  (F1)");
    EXPECT_STREQ(colorModeLabel(ColorMode::Neighbor), "Neighbour angle  (F2)");
    EXPECT_STREQ(colorModeLabel(ColorMode::Threshold), "Verdict  (F3)");
    EXPECT_STREQ(colorModeLabel(ColorMode::Kurtosis), "Kurtosis  (F4)");
    EXPECT_STREQ(colorModeLabel(ColorMode::TopPicks), "Top picks  (F5)");
}

TEST(PanelViewSection, NoPointBudgetReadsAll) {
    EXPECT_STREQ(maxPointsFormat(0), "all");
    EXPECT_STREQ(maxPointsFormat(150000), "%d");
}

TEST(PanelViewSection, DrawingWithoutInputRequestsNothingAndKeepsTheView) {
    test::HeadlessImGui imgui;
    test::TempFolder out;
    ViewerSession session(AnalysisOptions{}, out.path());
    session.view().color = ColorMode::Kurtosis;
    session.view().point_size = 5;
    PanelState panel;
    panel.point_budget_note = "software GL";
    PanelRequests requests;
    imgui.frameInWindow([&] { drawViewSection(session, panel, requests); });
    EXPECT_FALSE(requests.reset_view);
    EXPECT_EQ(session.view().color, ColorMode::Kurtosis);
    EXPECT_EQ(session.view().point_size, 5.0f);
    EXPECT_EQ(session.view().mode, ViewMode::View2D);
}

}  // namespace
}  // namespace landsite::app
