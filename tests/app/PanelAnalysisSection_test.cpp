// The Analysis section: the plane fit combo's rows, what Defaults keeps, and the section in a
// headless ImGui frame, which must leave the session's options alone when nothing moves.
#include "PanelAnalysisSection.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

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

// Issue 10: the vehicle and the vertical are in the panel, live like the other limits. The
// checkbox is pressed as the keyboard's navigation would (ActivateItem): the session gets the
// options at once.
TEST(PanelAnalysisSection, TheVerticalCheckboxSetsUpAutoLive) {
    AnalysisOptions options;
    options.vehicle_radius_m = 0.3;
    options.margin_m = 0.1;
    options.max_obstacle_m = 0.07;
    test::PanelUnderTest ui(options);
    ui.panel.editing = ui.session.options();
    const char* const kLabel = "Vertical from the ground (--up auto)";
    ImGuiID checkbox = 0;
    ui.imgui.frameInWindow([&] {
        drawAnalysisSection(ui.session, ui.panel);
        checkbox = ImGui::GetCurrentWindow()->GetID(kLabel);
        ImGui::ActivateItem(checkbox);
    });
    EXPECT_FALSE(ui.session.options().up_auto);
    ui.imgui.frameInWindow([&] { drawAnalysisSection(ui.session, ui.panel); });
    EXPECT_TRUE(ui.panel.editing.up_auto);
    EXPECT_TRUE(ui.session.options().up_auto) << "the session analyses with it at once";
    // The vehicle's sliders showed the values given and left them alone.
    EXPECT_EQ(ui.session.options().vehicle_radius_m, 0.3);
    EXPECT_EQ(ui.session.options().margin_m, 0.1);
    EXPECT_EQ(ui.session.options().max_obstacle_m, 0.07);
}

TEST(PanelAnalysisSection, TheVehiclesSpansLieInsideWhatCheckAllows) {
    for (const OptionSpan span : {kVehicleRadiusSpan, kMaxObstacleSpan}) {
        AnalysisOptions o;
        o.vehicle_radius_m = span.lo;
        o.max_obstacle_m = span.lo;
        EXPECT_NO_THROW(o.check());
        EXPECT_GT(span.lo, 0.0);
    }
    AnalysisOptions o;
    o.margin_m = kMarginSpan.lo;
    EXPECT_NO_THROW(o.check());
    EXPECT_LT(kVehicleRadiusSpan.lo, AnalysisOptions{}.vehicle_radius_m);
    EXPECT_GT(kVehicleRadiusSpan.hi, AnalysisOptions{}.vehicle_radius_m);
}

}  // namespace
}  // namespace landsite::app
