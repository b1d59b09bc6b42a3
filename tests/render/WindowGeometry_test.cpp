#include "WindowGeometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace landsite {
namespace {

TEST(WindowGeometry, AWindowRectIsTwoTrianglesShowingTheColumnsGiven) {
    std::vector<UiVertex> out;
    appendWindowRect(out, 10, 20, 30, 40, 0.25f, 0.5f);
    ASSERT_EQ(out.size(), 6u);
    const float want[6][4] = {{10, 20, 0.25f, 0}, {40, 20, 0.5f, 0}, {40, 60, 0.5f, 1},
                              {10, 20, 0.25f, 0}, {40, 60, 0.5f, 1}, {10, 60, 0.25f, 1}};
    for (int k = 0; k < 6; ++k) {
        EXPECT_FLOAT_EQ(out[k].position[0], want[k][0]);
        EXPECT_FLOAT_EQ(out[k].position[1], want[k][1]);
        EXPECT_FLOAT_EQ(out[k].uv[0], want[k][2]);
        EXPECT_FLOAT_EQ(out[k].uv[1], want[k][3]);
    }
}

TEST(WindowGeometry, BoundsOfPointsGrowByTheMargin) {
    const std::vector<WindowPoint> points = {{5, 7}, {2, 9}, {8, 1}};
    const WindowRect r = boundsOf(points, 3);
    EXPECT_FLOAT_EQ(r.x0, -1.0f);
    EXPECT_FLOAT_EQ(r.y0, -2.0f);
    EXPECT_FLOAT_EQ(r.x1, 11.0f);
    EXPECT_FLOAT_EQ(r.y1, 12.0f);
}

// A ring of rank `rank` seen as a square of side 40 about window (100, 100).
ViewModel ringsOfRanks(std::vector<int> ranks, std::vector<std::vector<WindowPoint>>& windows) {
    ViewModel model;
    for (int rank : ranks) {
        PickRing ring;
        ring.rank = rank;
        model.rings.push_back(ring);
        windows.push_back({{80, 80}, {120, 80}, {120, 120}, {80, 120}});
    }
    return model;
}

TEST(WindowGeometry, RankLabelsSitWherePlaceRankLabelSaysShowingTheirRanksColumn) {
    std::vector<std::vector<WindowPoint>> windows;
    const ViewModel model = ringsOfRanks({2, 0}, windows);  // rank 0: no label
    windows.push_back({});
    const std::vector<UiVertex> v = rankLabelRects(model, windows, 18, 22, 300, 200);
    ASSERT_EQ(v.size(), 6u);
    const WindowPoint at = placeRankLabel(windows[0], 18, 22, 300, 200).value();
    EXPECT_FLOAT_EQ(v[0].position[0], std::round(at.x));
    EXPECT_FLOAT_EQ(v[0].position[1], std::round(at.y));
    EXPECT_FLOAT_EQ(v[2].position[0], std::round(at.x) + 18);
    EXPECT_FLOAT_EQ(v[2].position[1], std::round(at.y) + 22);
    EXPECT_FLOAT_EQ(v[0].uv[0], 1.0f / kTopPickCount);
    EXPECT_FLOAT_EQ(v[2].uv[0], 2.0f / kTopPickCount);
}

TEST(WindowGeometry, ARingOutOfSightHasNoLabel) {
    std::vector<std::vector<WindowPoint>> windows;
    const ViewModel model = ringsOfRanks({1}, windows);
    windows[0] = {{-50, -50}, {-40, -50}};
    EXPECT_TRUE(rankLabelRects(model, windows, 18, 22, 300, 200).empty());
    windows[0].clear();  // behind the eye
    EXPECT_TRUE(rankLabelRects(model, windows, 18, 22, 300, 200).empty());
}

TEST(WindowGeometry, TheColourBarKeepsOffTheRingsAndIn2DTheSelectedAndPickedCells) {
    std::vector<std::vector<WindowPoint>> windows;
    ViewModel model = ringsOfRanks({1}, windows);
    windows.push_back({});  // a ring not seen adds nothing
    model.cells.resize(3);
    model.cells[0].pixels = {0, 2, 0, 2};
    model.cells[0].selected = true;
    model.cells[1].pixels = {2, 4, 0, 2};
    model.cells[1].pick_rank = 1;
    model.cells[2].pixels = {0, 2, 2, 4};
    ViewState view;
    view.color = ColorMode::TopPicks;
    const ImagePlacement image = placeImage(4, 4, 8, 8);  // scale 2
    const std::vector<WindowRect> avoid = colorBarAvoidRects(model, view, windows, 5.0f, &image);
    ASSERT_EQ(avoid.size(), 3u);
    EXPECT_FLOAT_EQ(avoid[0].x0, 75.0f);
    EXPECT_FLOAT_EQ(avoid[0].y1, 125.0f);
    EXPECT_FLOAT_EQ(avoid[1].x1, 4.0f);  // the selected cell, in window pixels
    EXPECT_FLOAT_EQ(avoid[1].y1, 4.0f);
    EXPECT_FLOAT_EQ(avoid[2].x0, 4.0f);  // the picked cell
    EXPECT_FLOAT_EQ(avoid[2].x1, 8.0f);
    // Picks count only in the TopPicks mode; no cell counts in 3D.
    view.color = ColorMode::Slope;
    EXPECT_EQ(colorBarAvoidRects(model, view, windows, 5.0f, &image).size(), 2u);
    EXPECT_EQ(colorBarAvoidRects(model, view, windows, 5.0f, nullptr).size(), 1u);
}

}  // namespace
}  // namespace landsite
