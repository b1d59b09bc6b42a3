// The Selection section: the rows of the clicked cell's table, the count and heading lines, and
// what a click on a landing site's row does to the selection.
#include "PanelSelectionSection.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "PanelUnderTest.h"
#include "landsite/analysis/CellResult.h"

namespace landsite::app {
namespace {

using Kind = CellTableRow::Kind;

TEST(PanelSelectionSection, ACellWithAPlaneShowsItsFiguresThenPointsVerdictAndReasons) {
    CellResult cell;
    cell.has_plane = true;
    cell.slope_deg = 3.2;
    cell.slope_sigma_deg = 0.104;
    cell.neighbor_deg = 4.126;
    cell.roughness_m = 0.0123;
    cell.rms_m = 0.004;
    cell.max_residual_m = 0.0316;
    cell.size_m = Eigen::Vector2d(0.5, 0.25);
    cell.centroid = Eigen::Vector3d(0.1, -0.2, 4.5);
    cell.points = 812;
    cell.verdict = Verdict::Unsafe;
    cell.reasons = kTooSteep | kTooRough;
    const std::vector<CellTableRow> rows = cellTableRows(cell);
    const std::vector<CellTableRow> expected = {
        {Kind::Figure, "Slope", "3.20\xC2\xB0  \xC2\xB1 0.10\xC2\xB0"},
        {Kind::Figure, "Neighbour angle", "4.13\xC2\xB0"},
        {Kind::Missing, "Kurtosis", "n/a"},
        {Kind::Figure, "Roughness", "12.3 mm"},
        {Kind::Figure, "RMS residual", "4.0 mm"},
        {Kind::Figure, "Max residual", "31.6 mm"},
        {Kind::Figure, "Size", "0.50 x 0.25 m"},
        {Kind::Figure, "Centre", "0.10, -0.20, 4.50 m"},
        {Kind::Figure, "Points", "812"},
        {Kind::Verdict, "Verdict", "unsafe"},
        {Kind::Reason, "", "too_steep"},
        {Kind::Reason, "", "too_rough"},
    };
    EXPECT_EQ(rows, expected);
    // Each figure once (issue 10: "Roughness" was listed twice).
    std::set<std::string> names;
    for (const CellTableRow& row : rows) {
        if (row.kind == Kind::Figure) {
            EXPECT_TRUE(names.insert(row.name).second) << row.name << " twice";
        }
    }
}

TEST(PanelSelectionSection, ACellWithoutAPlaneShowsSlopeAsNotAvailable) {
    CellResult cell;
    cell.points = 3;
    cell.verdict = Verdict::Unknown;
    cell.reasons = kTooFewPoints;
    const std::vector<CellTableRow> expected = {
        {Kind::Missing, "Slope", "n/a"},
        {Kind::Figure, "Points", "3"},
        {Kind::Verdict, "Verdict", "unknown"},
        {Kind::Reason, "", "too_few_points"},
    };
    EXPECT_EQ(cellTableRows(cell), expected);
}

TEST(PanelSelectionSection, TheCountAndTheHeadingRead) {
    EXPECT_EQ(selectionCountLabel(0), "0 cells selected");
    EXPECT_EQ(selectionCountLabel(1), "1 cell selected");
    EXPECT_EQ(selectionCountLabel(3), "3 cells selected");
    EXPECT_EQ(cellHeading({2, 3}, true), "Cell (2, 3)");
    EXPECT_EQ(cellHeading({12, 0}, false), "Cell (12, 0)  (deselected)");
}

TEST(PanelSelectionSection, ASitesRowSelectsItsCellButNeverDeselectsIt) {
    ViewState view;
    view.sticky_selection = true;
    view.selection = {{0, 0}, {4, 4}};
    showSiteCell(view, {2, 2});  // not selected: selected as a click would
    EXPECT_EQ(view.selection, (std::set<CellId>{{0, 0}, {2, 2}, {4, 4}}));
    EXPECT_TRUE(view.has_last_selected);
    EXPECT_EQ(view.last_selected, CellId(2, 2));

    showSiteCell(view, {4, 4});  // selected: a click would deselect it; the row only shows it
    EXPECT_EQ(view.selection, (std::set<CellId>{{0, 0}, {2, 2}, {4, 4}}));
    EXPECT_EQ(view.last_selected, CellId(4, 4));

    view.sticky_selection = false;
    showSiteCell(view, {1, 3});  // not sticky: the click selects just that cell
    EXPECT_EQ(view.selection, (std::set<CellId>{{1, 3}}));
    EXPECT_EQ(view.last_selected, CellId(1, 3));
}

TEST(PanelSelectionSection, DrawingWithoutAnAnalysisKeepsTheSelection) {
    test::PanelUnderTest ui;
    ui.session.view().selection = {{1, 1}};
    ui.imgui.frameInWindow([&] { drawSelectionSection(ui.session); });
    EXPECT_EQ(ui.session.view().selection, (std::set<CellId>{{1, 1}}));
    EXPECT_TRUE(ui.session.view().sticky_selection);
}

}  // namespace
}  // namespace landsite::app
