// The truth of single cells: slopes, the relief of one face against an edge, truly clear ground.
#include "landsite/evaluation/CellTruth.h"

#include <cmath>

#include <gtest/gtest.h>

#include "EvaluationTestScenes.h"
#include "landsite/analysis/GridBinning.h"
#include "landsite/core/Units.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

// The grid cell (30 x 30) whose pixels hold the image of camera-frame point p.
struct CellAt {
    int row = 0, col = 0;
};
CellAt cellAt(const GroundTruth& t, const Eigen::Vector3d& p, int side = 30) {
    const double i = t.camera.cy + t.camera.focal_px * p.y() / p.z();
    const double j = t.camera.cx + t.camera.focal_px * p.x() / p.z();
    return {static_cast<int>(i) * side / t.height(), static_cast<int>(j) * side / t.width()};
}

Eigen::Vector3d topCentre(const SceneObject& o) { return o.centre + 0.5 * o.size.z() * o.axes.col(2); }

const SceneObject& named(const GroundTruth& t, const std::string& name) {
    for (const SceneObject& o : t.objects)
        if (o.name == name) return o;
    throw std::runtime_error("no object " + name);
}

TEST(CellTruth, SlopesAreAnglesBetweenLines) {
    const Eigen::Vector3d up(0, 0, -1);
    EXPECT_NEAR(slopeAgainstDeg(Eigen::Vector3d(0, 0, 1), up), 0.0, 1e-9);  // n and -n alike
    const double s = std::sin(radians(30.0)), c = std::cos(radians(30.0));
    EXPECT_NEAR(slopeAgainstDeg(Eigen::Vector3d(s, 0, -c), up), 30.0, 1e-9);
    EXPECT_NEAR(lineAngleDeg(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 2, 0)), 90.0, 1e-9);
}

TEST(CellTruth, BoxTopIsOneFaceAndItsEdgeIsAHazard) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SyntheticScene s = makeScene(spec);
    const GridBinning binning(s.scene, 30, 30);
    const SceneObject& box = named(s.truth, "box 2");  // 0.32 x 0.30 x 0.45 m

    const CellAt top = cellAt(s.truth, topCentre(box));
    ASSERT_TRUE(cellWhollyOn(s.truth, binning.pixelBounds(top.row, top.col), box.id, box.top_normal));
    const CellHazard on_top = cellHazard(s.scene, s.truth, binning.cell(top.row, top.col), 25.0);
    EXPECT_GT(on_top.points, 50);
    EXPECT_LT(on_top.relief_m, 0.005);
    EXPECT_LT(on_top.mean_slope_deg, 0.5);
    EXPECT_FALSE(on_top.hazardous(0.05, 25.0));

    // The middle of the top's edge along its length: half the cell on the top, half 0.45 m lower.
    const Eigen::Vector3d edge = topCentre(box) + 0.5 * box.size.x() * box.axes.col(0);
    const CellAt at_edge = cellAt(s.truth, edge);
    const CellHazard across = cellHazard(s.scene, s.truth, binning.cell(at_edge.row, at_edge.col), 25.0);
    EXPECT_GT(across.relief_m, 0.2);
    EXPECT_GT(across.height_range_m, 0.4);
    EXPECT_TRUE(across.hazardous(0.05, 25.0));
}

// A cell holds part of an edge when one of its points lies within 2 cm of a true height change over
// 5 cm: the cell across box 2's edge does, the middle of its top and open ground do not, and a
// cell of ground points only a few centimetres from the box's foot does once the reach covers it.
TEST(CellTruth, ACellHoldsAnEdgeWhenAPointLiesNearAHeightChange) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SyntheticScene s = makeScene(spec);
    const GridBinning binning(s.scene, 30, 30);
    const SceneObject& box = named(s.truth, "box 2");
    const Eigen::Vector3d edge = topCentre(box) + 0.5 * box.size.x() * box.axes.col(0);
    const CellAt at_edge = cellAt(s.truth, edge);
    EXPECT_TRUE(holdsAnEdge(s.scene, s.truth, binning.cell(at_edge.row, at_edge.col), 0.02, 0.05));
    const CellAt top = cellAt(s.truth, topCentre(box));
    EXPECT_FALSE(holdsAnEdge(s.scene, s.truth, binning.cell(top.row, top.col), 0.02, 0.05));
    // The clear area "centre" holds nothing: its middle cell is open ground.
    const CellAt open = cellAt(s.truth, Eigen::Vector3d(0.0, 0.0, spec.camera_height_m));
    EXPECT_FALSE(holdsAnEdge(s.scene, s.truth, binning.cell(open.row, open.col), 0.02, 0.05));
    // A step over the limit counts, one under it does not: the box's edge is 0.45 m.
    EXPECT_FALSE(holdsAnEdge(s.scene, s.truth, binning.cell(at_edge.row, at_edge.col), 0.02, 0.5));
}

TEST(CellTruth, TiltedPalletTopHasNoReliefButItsSlope) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.tilt_deg = 21.29;
    const SyntheticScene s = makeScene(spec);
    const GridBinning binning(s.scene, 30, 30);
    const SceneObject& pallet = *s.truth.findObject(SurfaceLabel::Pallet);
    const CellAt c = cellAt(s.truth, topCentre(pallet));
    ASSERT_TRUE(cellWhollyOn(s.truth, binning.pixelBounds(c.row, c.col), pallet.id, pallet.top_normal));
    const CellHazard h = cellHazard(s.scene, s.truth, binning.cell(c.row, c.col), 25.0);
    EXPECT_NEAR(h.mean_slope_deg, 21.29, 0.01);
    EXPECT_LT(h.relief_m, 0.002);       // one plane
    EXPECT_GT(h.height_range_m, 0.02);  // which rises across the cell
    EXPECT_FALSE(h.hazardous(0.05, 25.0));
    EXPECT_TRUE(h.hazardous(0.05, 20.0));  // over a 20 degree limit
}

TEST(CellTruth, TrulyClearCellsKeepACellAwayFromObjects) {
    const SyntheticScene s = makeScene(test::levelPallet());
    const GridBinning binning(s.scene, 30, 30);
    const std::vector<std::uint8_t> clear = trulyClearCells(s.truth, binning, 25.0);
    const SceneObject& pallet = *s.truth.findObject(SurfaceLabel::Pallet);
    // The pallet spans x -0.6..0.6, y -1.0..-0.2 on the ground 2.44 m below: at f = 493 px its
    // near edge (y = -0.2) images at row 239.5 - 493 * 0.2 / 2.3 = 197, cell row 12 of 30 (16 px).
    const CellAt under = cellAt(s.truth, topCentre(pallet));
    EXPECT_FALSE(clear[static_cast<std::size_t>(under.row) * 30 + under.col]);
    int clear_cells = 0;
    for (int r = 0; r < 30; ++r)
        for (int c = 0; c < 30; ++c) {
            if (!clear[static_cast<std::size_t>(r) * 30 + c]) continue;
            ++clear_cells;
            // Neither the cell nor a neighbour sees the pallet.
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    if (rr < 0 || rr >= 30 || cc < 0 || cc >= 30) continue;
                    const GridBinning::PixelBounds b = binning.pixelBounds(rr, cc);
                    for (int i = b.y0; i < b.y1; ++i)
                        for (int j = b.x0; j < b.x1; ++j)
                            ASSERT_EQ(s.truth.surfaceLabel(i, j), SurfaceLabel::Ground) << r << "," << c;
                }
        }
    // Rows 0-10 lie partly beside the pallet; rows 14-29 (16 of 30) are open ground from side to side.
    EXPECT_GE(clear_cells, 16 * 30);
    EXPECT_LT(clear_cells, 900 - 60);
}

TEST(CellTruth, SteepGroundIsNotClear) {
    SynthSpec spec = test::flatGround();
    spec.ground_tilt_deg = 32.0;
    const SyntheticScene s = makeScene(spec);
    const GridBinning binning(s.scene, 30, 30);
    const std::vector<std::uint8_t> clear = trulyClearCells(s.truth, binning, 25.0);
    EXPECT_EQ(std::count(clear.begin(), clear.end(), 1), 0);
    const std::vector<std::uint8_t> lenient = trulyClearCells(s.truth, binning, 35.0);
    EXPECT_GT(std::count(lenient.begin(), lenient.end(), 1), 300);
}

}  // namespace
}  // namespace landsite
