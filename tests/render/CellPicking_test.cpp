#include "CellPicking.h"

#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

TEST(CellPicking, TheWindowIsTheClickAndItsRadiusInGlRows) {
    const PickWindow w = pickWindowAround(10, 5, 3, 100, 50);
    EXPECT_EQ(w.gl_y, 44);  // row 5 from the top of 50
    EXPECT_EQ(w.x0, 7);
    EXPECT_EQ(w.x1, 14);
    EXPECT_EQ(w.y0, 41);
    EXPECT_EQ(w.y1, 48);
    EXPECT_EQ(w.width(), 7);
    EXPECT_EQ(w.height(), 7);
}

TEST(CellPicking, TheWindowIsClippedToTheViewport) {
    const PickWindow corner = pickWindowAround(0, 0, 3, 100, 50);
    EXPECT_EQ(corner.x0, 0);
    EXPECT_EQ(corner.x1, 4);
    EXPECT_EQ(corner.y0, 46);
    EXPECT_EQ(corner.y1, 50);
    const PickWindow one = pickWindowAround(99, 49, 0, 100, 50);  // 2D: the pixel alone
    EXPECT_EQ(one.width(), 1);
    EXPECT_EQ(one.height(), 1);
    EXPECT_EQ(one.y0, 0);
}

TEST(CellPicking, TheNearestDrawnIdWins) {
    const PickWindow w = pickWindowAround(1, 1, 1, 3, 3);  // the whole 3 x 3 viewport, click in the middle
    // Rows from the bottom: an id in a corner and one beside the centre.
    std::vector<std::uint32_t> ids = {9, 0, 0,
                                      0, 0, 4,
                                      0, 0, 0};
    EXPECT_EQ(nearestPickId(ids, w), 4u);
    ids[4] = 6;  // the centre itself
    EXPECT_EQ(nearestPickId(ids, w), 6u);
    EXPECT_EQ(nearestPickId(std::vector<std::uint32_t>(9, 0), w), 0u);
}

TEST(CellPicking, OfTwoAsNearTheFirstReadWins) {
    const PickWindow w = pickWindowAround(1, 1, 1, 3, 3);
    const std::vector<std::uint32_t> ids = {0, 2, 0,
                                            0, 0, 0,
                                            0, 3, 0};
    EXPECT_EQ(nearestPickId(ids, w), 2u);
}

TEST(CellPicking, AnIdIsItsRowMajorCellPlusOne) {
    EXPECT_EQ(cellOfPickId(1, 12, 4), (CellId{0, 0}));
    EXPECT_EQ(cellOfPickId(7, 12, 4), (CellId{1, 2}));
    EXPECT_EQ(cellOfPickId(12, 12, 4), (CellId{2, 3}));
    EXPECT_FALSE(cellOfPickId(0, 12, 4).has_value());   // nothing drawn
    EXPECT_FALSE(cellOfPickId(13, 12, 4).has_value());  // past the grid
    EXPECT_FALSE(cellOfPickId(1, 12, 0).has_value());
}

}  // namespace
}  // namespace landsite
