// The Analysis section: the plane fit combo's rows, what Defaults keeps, and the section in a
// headless ImGui frame, which must leave the session's options alone when nothing moves.
#include "PanelAnalysisSection.h"

#include <gtest/gtest.h>

#include "PanelUnderTest.h"

namespace landsite::app {
namespace {

TEST(PanelAnalysisSection, TheFitCombosRowsAreDisparityTlsOls) {
    EXPECT_EQ(fitMethodRow(FitMethod::Disparity), 0);
    EXPECT_EQ(fitMethodRow(FitMethod::Tls), 1);
    EXPECT_EQ(fitMethodRow(FitMethod::Ols), 2);
    for (FitMethod fit : {FitMethod::Disparity, FitMethod::Tls, FitMethod::Ols})
        EXPECT_EQ(fitMethodAtRow(fitMethodRow(fit)), fit);
}

TEST(PanelAnalysisSection, DefaultsKeepTheVerticalAndTheThreads) {
    AnalysisOptions edited;
    edited.rows = 7;
    edited.cols = 9;
    edited.fit = FitMethod::Ols;
    edited.max_slope_deg = 40;
    edited.min_points = 99;
    edited.up = Eigen::Vector3d(0, 1, 0);
    edited.threads = 3;
    const AnalysisOptions reset = defaultsKeepingSetup(edited);
    const AnalysisOptions defaults;
    EXPECT_EQ(reset.rows, defaults.rows);
    EXPECT_EQ(reset.cols, defaults.cols);
    EXPECT_EQ(reset.fit, defaults.fit);
    EXPECT_EQ(reset.max_slope_deg, defaults.max_slope_deg);
    EXPECT_EQ(reset.min_points, defaults.min_points);
    EXPECT_EQ(reset.up, Eigen::Vector3d(0, 1, 0));
    EXPECT_EQ(reset.threads, 3);
}

TEST(PanelAnalysisSection, DrawingWithoutInputLeavesTheOptionsAsTheyAre) {
    AnalysisOptions options;
    options.rows = 5;
    options.cols = 6;
    options.max_slope_deg = 12.5;
    test::PanelUnderTest ui(options);
    ui.panel.editing = ui.session.options();
    ui.imgui.frameInWindow([&] { drawAnalysisSection(ui.session, ui.panel); });
    EXPECT_EQ(ui.panel.editing.rows, 5);
    EXPECT_EQ(ui.panel.editing.cols, 6);
    EXPECT_EQ(ui.panel.editing.max_slope_deg, 12.5);
    EXPECT_EQ(ui.session.options().rows, 5);
    EXPECT_FALSE(ui.session.analysing()) << "no slider moved, so nothing was re-analysed";
}

}  // namespace
}  // namespace landsite::app
