#include "landsite/app/Selection.h"

#include <set>

#include <gtest/gtest.h>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite::app {
namespace {

using Cells = std::set<CellId>;

TEST(Selection, StickyClicksToggleCellsInTheSet) {
    ViewState v;
    ASSERT_TRUE(v.sticky_selection);
    clickCell(v, CellId{1, 2});
    clickCell(v, CellId{3, 4});
    EXPECT_EQ(v.selection, (Cells{{1, 2}, {3, 4}}));
    EXPECT_TRUE(v.has_last_selected);
    EXPECT_EQ(v.last_selected, (CellId{3, 4}));
    // A second click takes the cell out again, and its figures stay in view.
    clickCell(v, CellId{1, 2});
    EXPECT_EQ(v.selection, (Cells{{3, 4}}));
    EXPECT_EQ(v.last_selected, (CellId{1, 2}));
}

TEST(Selection, AStickyMissChangesNothing) {
    ViewState v;
    clickCell(v, CellId{0, 0});
    clickCell(v, std::nullopt);
    EXPECT_EQ(v.selection, (Cells{{0, 0}}));
    EXPECT_TRUE(v.has_last_selected);
}

TEST(Selection, WithoutStickyAClickSelectsJustThatCell) {
    ViewState v;
    v.selection = {{0, 0}, {0, 1}, {5, 5}};
    v.sticky_selection = false;
    clickCell(v, CellId{2, 3});
    EXPECT_EQ(v.selection, (Cells{{2, 3}}));
    EXPECT_EQ(v.last_selected, (CellId{2, 3}));
    // Clicking it again keeps it (no toggle off when sticky is off), as the thesis.
    clickCell(v, CellId{2, 3});
    EXPECT_EQ(v.selection, (Cells{{2, 3}}));
}

TEST(Selection, WithoutStickyAMissClearsTheSelection) {
    ViewState v;
    v.sticky_selection = false;
    clickCell(v, CellId{2, 3});
    clickCell(v, std::nullopt);
    EXPECT_TRUE(v.selection.empty());
    EXPECT_FALSE(v.has_last_selected);
}

GridAnalysis analysisWith(int rows, int cols, std::initializer_list<CellId> safe) {
    GridAnalysis a;
    a.options.rows = rows;
    a.options.cols = cols;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            CellResult cell;
            cell.corners.fill(Eigen::Vector3d::Zero());  // Eigen leaves them uninitialised
            cell.row = r;
            cell.col = c;
            cell.verdict = Verdict::Unsafe;
            for (const CellId& id : safe)
                if (id == CellId{r, c}) cell.verdict = Verdict::Safe;
            a.cells.push_back(cell);
        }
    return a;
}

TEST(Selection, SelectSafeCellsAddsEverySafeCell) {
    const GridAnalysis a = analysisWith(3, 3, {{0, 0}, {1, 2}, {2, 2}});
    ViewState v;
    v.selection = {{1, 1}, {2, 2}};
    EXPECT_EQ(selectSafeCells(v, a), 2);  // (2, 2) was selected already
    EXPECT_EQ(v.selection, (Cells{{0, 0}, {1, 1}, {1, 2}, {2, 2}}));
    EXPECT_EQ(selectSafeCells(v, a), 0);
    EXPECT_EQ(selectSafeCells(v, analysisWith(2, 2, {})), 0);
}

TEST(Selection, ClipSelectionDropsCellsOutsideTheGrid) {
    ViewState v;
    v.selection = {{0, 0}, {2, 1}, {1, 4}, {4, 4}};
    v.has_last_selected = true;
    v.last_selected = {4, 4};
    clipSelection(v, 3, 3);
    EXPECT_EQ(v.selection, (Cells{{0, 0}, {2, 1}}));
    EXPECT_FALSE(v.has_last_selected);
    v.has_last_selected = true;
    v.last_selected = {2, 1};
    clipSelection(v, 3, 3);
    EXPECT_TRUE(v.has_last_selected);
}

}  // namespace
}  // namespace landsite::app
