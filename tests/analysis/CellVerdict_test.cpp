// The cells' verdicts on hand-made cells: the neighbour angle of the thesis's ProximityEvaluation,
// each limit's reason, what makes a cell unknown, and what the thesis's criteria leave out.
#include "landsite/analysis/CellVerdict.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "landsite/analysis/PlaneFit.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {

using Eigen::Vector3d;

// A rows x cols grid of level cells with planes and enough points, normals straight up.
std::vector<CellResult> levelCells(int rows, int cols) {
    std::vector<CellResult> cells(static_cast<std::size_t>(rows) * cols);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            CellResult& cell = cells[static_cast<std::size_t>(r) * cols + c];
            cell.row = r;
            cell.col = c;
            cell.points = 500;
            cell.has_plane = true;
            cell.normal = Vector3d::UnitZ();
        }
    return cells;
}

Vector3d tiltedAboutX(double deg) { return Vector3d(0, -std::sin(radians(deg)), std::cos(radians(deg))); }

TEST(CellVerdict, NeighbourAngleIsTheMeanOverTheNeighboursWithPlanes) {
    std::vector<CellResult> cells = levelCells(3, 3);
    cells[4].normal = tiltedAboutX(10.0);  // the centre
    cells[0].has_plane = false;            // a corner without a plane
    measureNeighbourAngles(cells, 3, 3);
    ASSERT_TRUE(cells[4].neighbor_deg);
    EXPECT_NEAR(*cells[4].neighbor_deg, 10.0, 1e-9) << "7 neighbours, each 10 degrees off";
    // Corner (0, 2): neighbours (0, 1), (1, 1), (1, 2); only the centre differs.
    ASSERT_TRUE(cells[2].neighbor_deg);
    EXPECT_NEAR(*cells[2].neighbor_deg, 10.0 / 3, 1e-9);
    // Edge (1, 0): neighbours (0, 1), (1, 1), (2, 0), (2, 1) with planes, (0, 0) without.
    ASSERT_TRUE(cells[3].neighbor_deg);
    EXPECT_NEAR(*cells[3].neighbor_deg, 10.0 / 4, 1e-9);
    EXPECT_FALSE(cells[0].neighbor_deg) << "no plane, no angle";
}

// Issue 10: a wall cell showed a neighbour angle of 117 degrees. Two faces of a fold, each normal
// turned toward the vertical (50 and 70 degrees off it, leaning apart), meet at 60 degrees.
TEST(CellVerdict, TheAngleBetweenTwoPlanesIsAtMostNinety) {
    std::vector<CellResult> cells = levelCells(1, 2);
    cells[0].normal = tiltedAboutX(50.0);
    cells[1].normal = tiltedAboutX(-70.0);
    EXPECT_NEAR(angleBetweenDegrees(cells[0].normal, cells[1].normal), 120.0, 1e-9) << "the normals";
    measureNeighbourAngles(cells, 1, 2);
    ASSERT_TRUE(cells[0].neighbor_deg);
    EXPECT_NEAR(*cells[0].neighbor_deg, 60.0, 1e-9);
    EXPECT_NEAR(*cells[1].neighbor_deg, 60.0, 1e-9);
}

TEST(CellVerdict, AnAloneCellHasNoNeighbourAndIsUnknown) {
    std::vector<CellResult> cells = levelCells(1, 3);
    cells[0].has_plane = cells[2].has_plane = false;
    cells[0].points = cells[2].points = 2;
    AnalysisOptions o;
    o.rows = 1;
    o.cols = 3;
    judgeCells(cells, o);
    EXPECT_FALSE(cells[1].neighbor_deg);
    EXPECT_EQ(cells[1].verdict, Verdict::Unknown);
    EXPECT_EQ(cells[1].reasons, static_cast<std::uint32_t>(kNoNeighbors));
    EXPECT_EQ(cells[0].reasons, static_cast<std::uint32_t>(kTooFewPoints));
}

TEST(CellVerdict, EachLimitGivesItsReason) {
    AnalysisOptions o;
    CellResult cell = levelCells(1, 1)[0];
    cell.neighbor_deg = 0.5;
    judgeCell(cell, o);
    EXPECT_EQ(cell.verdict, Verdict::Safe);
    EXPECT_EQ(cell.reasons, 0u);

    CellResult steep = cell;
    steep.slope_deg = o.max_slope_deg + 1;
    judgeCell(steep, o);
    EXPECT_EQ(steep.reasons, static_cast<std::uint32_t>(kTooSteep));
    // Under the limit, but not by slope_confidence sigmas.
    CellResult uncertain = cell;
    uncertain.slope_deg = o.max_slope_deg - 1;
    uncertain.slope_sigma_deg = 2.0 / o.slope_confidence;
    judgeCell(uncertain, o);
    EXPECT_EQ(uncertain.reasons, static_cast<std::uint32_t>(kSlopeUncertain));
    EXPECT_EQ(uncertain.verdict, Verdict::Unsafe);

    CellResult rough = cell;
    rough.roughness_m = o.max_residual_m * 1.5;
    rough.step_m = o.max_step_m * 1.5;
    rough.neighbor_deg = o.max_neighbor_deg + 1;
    judgeCell(rough, o);
    EXPECT_EQ(rough.reasons, static_cast<std::uint32_t>(kTooRough | kStep | kNeighborsDiffer));

    // The thesis judged slope and neighbour angle only, and had no sigma.
    AnalysisOptions thesis = o;
    thesis.criteria = Criteria::Thesis;
    judgeCell(rough, thesis);
    EXPECT_EQ(rough.reasons, static_cast<std::uint32_t>(kNeighborsDiffer));
    judgeCell(uncertain, thesis);
    EXPECT_EQ(uncertain.verdict, Verdict::Safe);
}

TEST(CellVerdict, FewPointsOrNoPlaneIsUnknownWhateverElse) {
    AnalysisOptions o;
    CellResult few = levelCells(1, 1)[0];
    few.neighbor_deg = 0.0;
    few.points = o.min_points - 1;
    few.slope_deg = 80;  // not judged: unknown is not unsafe
    judgeCell(few, o);
    EXPECT_EQ(few.verdict, Verdict::Unknown);
    EXPECT_EQ(few.reasons, static_cast<std::uint32_t>(kTooFewPoints));
    CellResult line = levelCells(1, 1)[0];
    line.has_plane = false;
    judgeCell(line, o);
    EXPECT_EQ(line.verdict, Verdict::Unknown);
    EXPECT_EQ(line.reasons, static_cast<std::uint32_t>(kNoPlane));
}

TEST(CellVerdict, NamesOfVerdictsAndReasons) {
    EXPECT_STREQ(toString(Verdict::Safe), "safe");
    EXPECT_STREQ(toString(Verdict::Unsafe), "unsafe");
    EXPECT_STREQ(toString(Verdict::Unknown), "unknown");
    EXPECT_EQ(reasonNames(kTooRough | kTooFewPoints | kNoNeighbors),
              (std::vector<std::string>{"too_few_points", "too_rough", "no_neighbors"}));
    EXPECT_EQ(reasonNames(kNoPlane | kTooSteep | kSlopeUncertain | kNeighborsDiffer),
              (std::vector<std::string>{"no_plane", "too_steep", "slope_uncertain", "neighbors_differ"}));
    EXPECT_EQ(reasonNames(kStep | kKurtosis), (std::vector<std::string>{"step", "kurtosis"}));
    EXPECT_TRUE(reasonNames(0).empty());
}

}  // namespace
}  // namespace landsite
