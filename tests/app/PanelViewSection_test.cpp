// The View section: the colour modes' labels with their keys, the point budget's format, and the
// section in a headless ImGui frame.
#include "PanelViewSection.h"

#include <string>

#include <gtest/gtest.h>

#include "PanelUnderTest.h"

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

// Issue 10: "limited to 150000" stayed after Max points was set to all.
TEST(PanelViewSection, TheBudgetLineFollowsTheBudget) {
    EXPECT_EQ(pointBudgetLine("software GL (llvmpipe)", 150000), "software GL (llvmpipe): 3D view limited to 150000 points");
    EXPECT_EQ(pointBudgetLine("software GL (llvmpipe)", 300000), "software GL (llvmpipe): 3D view limited to 300000 points");
    EXPECT_EQ(pointBudgetLine("software GL (llvmpipe)", 0), "") << "all points: nothing is limited";
    EXPECT_EQ(pointBudgetLine("", 5000), "3D view limited to 5000 points");
}

TEST(PanelViewSection, DrawingWithoutInputRequestsNothingAndKeepsTheView) {
    test::PanelUnderTest ui;
    ui.session.view().color = ColorMode::Kurtosis;
    ui.session.view().point_size = 5;
    ui.panel.point_budget_reason = "software GL";
    ui.imgui.frameInWindow([&] { drawViewSection(ui.session, ui.panel, ui.requests); });
    EXPECT_FALSE(ui.requests.reset_view);
    EXPECT_EQ(ui.session.view().color, ColorMode::Kurtosis);
    EXPECT_EQ(ui.session.view().point_size, 5.0f);
    EXPECT_EQ(ui.session.view().mode, ViewMode::View2D);
}

}  // namespace
}  // namespace landsite::app
