// The ground frame, the camera model and the hazards between cells on synthetic scenes whose truth
// is known: the estimates must find the ground a scene was made with.
#include "landsite/analysis/GroundFrame.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "SceneTruth.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/analysis/PinholeModel.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::acceptance {
namespace {

SynthSpec obstacles(std::uint64_t seed = 1) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    spec.seed = seed;
    return spec;
}

TEST(PinholeModel, RecoversTheCameraASceneWasMadeWith) {
    const SyntheticScene s = makeScene(obstacles());
    const PinholeModel m = estimatePinhole(s.scene);
    ASSERT_TRUE(m.valid);
    // Points sit on their pixel's ray through its centre, so the fit is exact but for float rounding.
    EXPECT_NEAR(m.fx, s.truth.camera.focal_px, 0.05);
    EXPECT_NEAR(m.fy, s.truth.camera.focal_px, 0.05);
    EXPECT_NEAR(m.cx, s.truth.camera.cx, 0.05);
    EXPECT_NEAR(m.cy, s.truth.camera.cy, 0.05);
    EXPECT_LT(m.rms_px, 0.01);
    const auto pixel = m.project(Eigen::Vector3d(0.5, -0.25, 2.0));
    ASSERT_TRUE(pixel);
    EXPECT_NEAR(pixel->y(), s.truth.camera.cx + s.truth.camera.focal_px * 0.25, 0.1);  // column
    EXPECT_NEAR(pixel->x(), s.truth.camera.cy - s.truth.camera.focal_px * 0.125, 0.1);  // row
    EXPECT_FALSE(m.project(Eigen::Vector3d(0, 0, -1)));
}

TEST(PinholeModel, TooFewPointsGiveNoModel) {
    Scene scene;
    scene.image.width = 10;
    scene.image.height = 10;
    for (int k = 0; k < 10; ++k) {
        Point p;
        p.x = static_cast<float>(k);
        p.z = 2.0f;
        p.j = k;
        scene.points.push_back(p);
    }
    EXPECT_FALSE(estimatePinhole(scene).valid);
}

TEST(GroundFrame, FindsTheLevelGroundAmongObstacles) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const SyntheticScene s = makeScene(obstacles(seed));
        AnalysisOptions o;
        const GridAnalysis a = analyzeScene(s.scene, o);
        const GroundFrame& g = a.estimated_ground;
        ASSERT_TRUE(g.valid) << seed;
        // Boxes, barrels, a ramp and a 0.15 m plateau cover a third of the view; the ground wins.
        EXPECT_LT(angleDeg(g.up, s.truth.up), 0.5) << seed;
        EXPECT_NEAR(g.camera_height_m, s.truth.spec.camera_height_m, 0.02) << seed;
        EXPECT_GT(g.inlier_cells, 300) << seed;
        EXPECT_GT(g.up.dot(s.truth.up), 0) << "up points at the camera";
        // The frame's origin is the point below the camera, and its axes the camera's x and y.
        EXPECT_NEAR(g.origin.x(), 0.0, 0.05);
        EXPECT_NEAR(g.origin.y(), 0.0, 0.05);
        EXPECT_GT(g.axis_u.x(), 0.999);
        EXPECT_GT(g.axis_v.y(), 0.999);
        const Eigen::Vector3d p(0.3, -0.2, 2.44);
        EXPECT_TRUE(g.fromGround(g.toGround(p), g.heightOf(p)).isApprox(p, 1e-9));
    }
}

// A camera looking 57 degrees off the vertical at level ground: synth tilts the ground instead,
// which is the same picture. Judged against the camera's axis every cell is too steep; judged
// against the ground it finds (--up auto) the ground is level and safe.
TEST(GroundFrame, ATiltedCameraStillSeesLevelGroundAsLevel) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Holes;
    spec.holes.clear();
    spec.ground_tilt_deg = 57.0;
    spec.camera_height_m = 1.5;
    spec.max_depth_m = 8.0;
    const SyntheticScene s = makeScene(spec);
    AnalysisOptions o;
    o.rows = o.cols = 15;
    const GridAnalysis fixed = analyzeScene(s.scene, o);
    EXPECT_EQ(fixed.count(Verdict::Safe), 0);
    o.up_auto = true;
    const GridAnalysis a = analyzeScene(s.scene, o);
    ASSERT_TRUE(a.ground.valid);
    EXPECT_NEAR(a.ground.camera_tilt_deg, 57.0, 1.0);
    // synth tilts the ground about the point 1.5 m along the optical axis: the plane is 1.5 cos 57 away.
    EXPECT_NEAR(a.ground.camera_height_m, 1.5 * std::cos(radians(57.0)), 0.02);
    EXPECT_LT(angleDeg(a.options.up, s.truth.ground_normal), 1.0);
    int planar = 0;
    for (const CellResult& c : a.cells) planar += c.has_plane && c.points >= o.min_points;
    EXPECT_GT(a.count(Verdict::Safe), planar * 8 / 10);
    EXPECT_FALSE(a.sites.empty());
}

TEST(GroundFrame, AGivenVerticalFixesTheNormalAndFitsTheHeight) {
    const SyntheticScene s = makeScene(obstacles());
    AnalysisOptions o;
    o.up = Eigen::Vector3d(0, 0, 1);  // either sign: the frame's points at the camera
    const GridAnalysis a = analyzeScene(s.scene, o);
    ASSERT_TRUE(a.ground.valid);
    EXPECT_TRUE(a.ground.up.isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
    EXPECT_NEAR(a.ground.camera_height_m, 2.44, 0.01);
    EXPECT_NEAR(a.ground.camera_tilt_deg, 0.0, 1e-9);
}

TEST(GroundFrame, NoCellsGiveNoGround) {
    std::vector<CellResult> cells(4);
    const GroundFrame g = estimateGroundFrame(cells, std::nullopt);
    EXPECT_FALSE(g.valid);
    EXPECT_EQ(g.fitted_cells, 0);
}

// The obstacles stand out as obstructions (most of their edges fall inside cells, which are then
// too rough; GridAnalysis.AStepBetweenCells... covers an edge on a cell boundary), and the clear
// areas hold neither obstructions nor steps.
TEST(CellHazards, ObstaclesAreObstructionsAndClearAreasHoldNone) {
    const SyntheticScene s = makeScene(obstacles());
    AnalysisOptions o;
    const GridAnalysis a = analyzeScene(s.scene, o);
    int obstructions = 0, steps = 0;
    for (const CellResult& c : a.cells) {
        steps += (c.reasons & kStep) != 0;
        obstructions += c.obstruction;
    }
    std::printf("%d step cells, %d obstructions\n", steps, obstructions);
    EXPECT_GT(obstructions, 40);
    // Every cell wholly on the top of a box 0.3 or 0.45 m high, or touching one, is no site.
    for (const SceneObject& obj : s.truth.objects) {
        if (obj.label != SurfaceLabel::Box || obj.height_m < 0.25) continue;
        for (const LandingSite& site : a.sites) {
            const Eigen::Vector3d top = obj.centre + 0.5 * obj.size.z() * obj.axes.col(2);
            const Eigen::Vector2d g = a.ground.toGround(top);
            EXPECT_GT((site.ground - g).norm(), o.vehicle_radius_m) << obj.name;
        }
    }
    // No obstruction and no step on a clear area's cells.
    for (const CellResult& c : a.cells)
        for (const ClearArea& area : s.truth.clear_areas)
            if (cellInside(s.truth, c.pixels, area)) {
                EXPECT_FALSE(c.obstruction) << c.row << "," << c.col;
                EXPECT_FALSE(c.reasons & kStep) << c.row << "," << c.col;
            }
}

}  // namespace
}  // namespace landsite::acceptance
