#include "landsite/render/ViewModel.h"

#include <gtest/gtest.h>

namespace landsite {
namespace {

// A 2 x 3 analysis written by hand: what each cell says is chosen to exercise every colour rule.
GridAnalysis handMadeAnalysis() {
    GridAnalysis a;
    a.options.rows = 2;
    a.options.cols = 3;
    a.options.max_slope_deg = 20.0;
    a.options.max_neighbor_deg = 30.0;
    a.cells.resize(6);
    for (int k = 0; k < 6; ++k) {
        CellResult& c = a.cells[k];
        c.row = k / 3;
        c.col = k % 3;
        c.pixels = {c.col * 10, c.col * 10 + 10, c.row * 8, c.row * 8 + 8};
        c.has_plane = true;
        c.verdict = Verdict::Safe;
        c.neighbor_deg = 5.0;
        c.kurtosis = 0.0;
    }
    a.cells[0].slope_deg = 0.0;
    a.cells[1].slope_deg = 20.0;  // at the limit: mid-scale
    a.cells[2].slope_deg = 75.0;  // beyond 2 x limit: clamps to the top
    a.cells[2].verdict = Verdict::Unsafe;
    a.cells[3].has_plane = false;  // too few points
    a.cells[3].verdict = Verdict::Unknown;
    a.cells[3].neighbor_deg.reset();
    a.cells[3].kurtosis.reset();
    a.cells[4].neighbor_deg.reset();  // a plane but no neighbours to compare with
    a.cells[4].kurtosis = 2.0;
    a.cells[5].neighbor_deg = 45.0;
    return a;
}

LandingSite site(int rank, int row, int col) {
    LandingSite s;
    s.rank = rank;
    s.row = row;
    s.col = col;
    return s;
}

TEST(ViewModel, ThresholdModeColoursByVerdict) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Threshold;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.cells.size(), 6u);
    EXPECT_EQ(m.cells[0].fill, kSafeColor);
    EXPECT_EQ(m.cells[2].fill, kUnsafeColor);
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);
    EXPECT_EQ(m.bar.title, "VERDICT");
    EXPECT_FALSE(m.bar.scale.has_value());
    ASSERT_EQ(m.bar.swatches.size(), 3u);
    EXPECT_EQ(m.bar.swatches[1].label, "UNSAFE");
    EXPECT_EQ(m.bar.swatches[1].color, kUnsafeColor);
}

TEST(ViewModel, SlopeModeMapsZeroToTwiceTheLimitOntoViridis) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Slope;
    const ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[0].fill, viridis(0.0));
    EXPECT_EQ(m.cells[1].fill, viridis(0.5));
    EXPECT_EQ(m.cells[2].fill, viridis(1.0));
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);  // no plane, no slope
    ASSERT_TRUE(m.bar.scale.has_value());
    EXPECT_EQ(m.bar.title, "SLOPE (DEG)");
    EXPECT_DOUBLE_EQ(m.bar.scale->min, 0.0);
    EXPECT_DOUBLE_EQ(m.bar.scale->max, 40.0);
    ASSERT_TRUE(m.bar.scale->threshold.has_value());
    EXPECT_DOUBLE_EQ(*m.bar.scale->threshold, 20.0);
}

TEST(ViewModel, NeighborAndKurtosisModesGreyWhereTheFigureIsMissing) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Neighbor;
    ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[4].fill, kUnknownColor);
    EXPECT_EQ(m.cells[0].fill, viridis(5.0 / 60.0));
    EXPECT_EQ(m.cells[5].fill, viridis(45.0 / 60.0));
    EXPECT_DOUBLE_EQ(*m.bar.scale->threshold, 30.0);

    view.color = ColorMode::Kurtosis;
    m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);
    EXPECT_EQ(m.cells[0].fill, viridis(0.25));  // 0 on -2 .. 6
    EXPECT_EQ(m.cells[4].fill, viridis(0.5));   // 2
    EXPECT_FALSE(m.bar.scale->threshold.has_value());
    EXPECT_EQ(m.bar.title, "KURTOSIS");
}

TEST(ViewModel, TopPicksHighlightsTheBestThreeByRankAndDimsTheRest) {
    GridAnalysis a = handMadeAnalysis();
    // Listed out of order, and four of them: only ranks 1..3 are picks.
    a.sites = {site(4, 1, 1), site(2, 0, 2), site(1, 1, 2), site(3, 0, 0)};
    ViewState view;
    view.color = ColorMode::TopPicks;
    const ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[5].pick_rank, 1);
    EXPECT_EQ(m.cells[2].pick_rank, 2);
    EXPECT_EQ(m.cells[0].pick_rank, 3);
    EXPECT_EQ(m.cells[4].pick_rank, 0);
    EXPECT_EQ(m.cells[5].fill, kPickColors[0]);
    EXPECT_EQ(m.cells[2].fill, kPickColors[1]);
    EXPECT_EQ(m.cells[0].fill, kPickColors[2]);
    EXPECT_EQ(m.cells[4].fill, kDimmedColor);
    EXPECT_EQ(m.cells[1].fill, kDimmedColor);
    EXPECT_EQ(m.bar.swatches.size(), 4u);
}

TEST(ViewModel, TopPickRanksIgnoreSitesOutsideTheGrid) {
    GridAnalysis a = handMadeAnalysis();
    a.sites = {site(1, 7, 7), site(2, 1, 0)};
    const std::vector<int> ranks = topPickRanks(a);
    EXPECT_EQ(ranks[3], 1);  // the first site that is a cell
    EXPECT_EQ(std::count(ranks.begin(), ranks.end(), 0), 5);
}

TEST(ViewModel, SelectionDrivesOverlayIn2DAndPlanesIn3D) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.selection = {{0, 1}, {1, 0}, {5, 5}};  // the last is outside the grid
    ViewModel m = buildViewModel(a, view);
    EXPECT_TRUE(m.cells[1].selected);
    EXPECT_TRUE(m.cells[3].selected);
    EXPECT_FALSE(m.cells[0].selected);
    EXPECT_EQ(m.overlay_cells, (std::vector<int>{1, 3}));
    EXPECT_TRUE(m.plane_cells.empty());  // 2D draws no planes but the overlay's

    view.overlay3d = false;
    EXPECT_TRUE(buildViewModel(a, view).overlay_cells.empty());

    view.mode = ViewMode::View3D;
    m = buildViewModel(a, view);
    EXPECT_TRUE(m.overlay_cells.empty());
    EXPECT_EQ(m.plane_cells, (std::vector<int>{0, 1, 2, 4, 5}));  // cell 3 has no plane
    view.show_planes = false;  // key B
    EXPECT_TRUE(buildViewModel(a, view).plane_cells.empty());
}

TEST(ViewModel, CellsCarryTheirIdsAndPixelBounds) {
    const GridAnalysis a = handMadeAnalysis();
    const ViewModel m = buildViewModel(a, ViewState{});
    EXPECT_EQ(m.rows, 2);
    EXPECT_EQ(m.cols, 3);
    EXPECT_EQ(m.cells[5].id, (CellId{1, 2}));
    EXPECT_EQ(m.cells[5].pixels.x0, 20);
    EXPECT_EQ(m.cells[5].pixels.y1, 16);
    EXPECT_FALSE(m.cells[3].has_plane);
}

TEST(ViewModel, ToleratesAnAnalysisWithTooFewCells) {
    GridAnalysis a = handMadeAnalysis();
    a.cells.resize(4);  // a caller's mistake must not read past the vector
    const ViewModel m = buildViewModel(a, ViewState{});
    EXPECT_EQ(m.cells.size(), 4u);
}

TEST(ViewModel, ColorScalePositionClamps) {
    const ColorScale s{"X", "", -2.0, 6.0, std::nullopt};
    EXPECT_DOUBLE_EQ(s.position(-2.0), 0.0);
    EXPECT_DOUBLE_EQ(s.position(2.0), 0.5);
    EXPECT_DOUBLE_EQ(s.position(100.0), 1.0);
    EXPECT_DOUBLE_EQ(s.position(-100.0), 0.0);
}

}  // namespace
}  // namespace landsite
