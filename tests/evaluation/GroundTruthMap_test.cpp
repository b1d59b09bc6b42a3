// Discs of the vehicle's radius judged against the true surface: clear ground, a disc on an
// object, an object within the margin, a disc partly out of view, steep ground.
#include "landsite/evaluation/GroundTruthMap.h"

#include <gtest/gtest.h>

#include "EvaluationTestScenes.h"
#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/core/Error.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

// The horizontal place of ground position (x, y) in the camera's x, y, at the camera's height.
Eigen::Vector2d placeOf(const GroundTruthMap& map, const GroundTruth& t, double x, double y) {
    return map.horizontal(Eigen::Vector3d(x, y, t.spec.camera_height_m));
}

TEST(GroundTruthMap, DiscBelowTheCameraOnFlatGroundIsClear) {
    const SyntheticScene s = makeScene(test::flatGround());
    const GroundTruthMap map(s.truth);
    EXPECT_GT(map.seenPixels(), 150u * 110u);  // 3.2 x 2.4 m at 2 cm
    const DiscTruth d = map.judgeDisc(placeOf(map, s.truth, 0, 0), TruthLimits{});
    EXPECT_TRUE(d.in_view);
    EXPECT_TRUE(d.level);
    EXPECT_TRUE(d.flat);
    EXPECT_TRUE(d.margin_clear);
    EXPECT_TRUE(d.clear()) << d.describe(s.truth);
    EXPECT_LT(d.relief_m, 1e-3);
    EXPECT_EQ(d.describe(s.truth), "");
    EXPECT_FALSE(map.findClearDiscs(TruthLimits{}).empty());
}

TEST(GroundTruthMap, DiscReachingPastTheImageIsNotInView) {
    const SyntheticScene s = makeScene(test::flatGround());
    const GroundTruthMap map(s.truth);
    // The view ends 2.44 * 319.5 / 493 = 1.58 m to the right; a 0.5 m disc at 1.3 m reaches 1.8.
    const DiscTruth d = map.judgeDisc(placeOf(map, s.truth, 1.3, 0), TruthLimits{});
    EXPECT_FALSE(d.in_view);
    EXPECT_FALSE(d.clear());
    EXPECT_GT(d.unseen_share, 0.05);
    EXPECT_LT(d.unseen_share, 0.3);
    EXPECT_NE(d.describe(s.truth).find("outside the view"), std::string::npos);
}

TEST(GroundTruthMap, DiscOnThePalletHoldsAStep) {
    const SyntheticScene s = makeScene(test::levelPallet());
    const GroundTruthMap map(s.truth);
    const DiscTruth d = map.judgeDisc(placeOf(map, s.truth, 0, -0.6), TruthLimits{});
    EXPECT_TRUE(d.in_view);
    EXPECT_FALSE(d.flat);
    EXPECT_NEAR(d.relief_m, 0.14, 0.01);  // the pallet's top over the ground beside it
    EXPECT_FALSE(d.clear());
    EXPECT_NE(d.describe(s.truth).find("step: pallet"), std::string::npos) << d.describe(s.truth);
}

TEST(GroundTruthMap, PalletWithinTheMarginIsAnObstacle) {
    const SyntheticScene s = makeScene(test::levelPallet());
    const GroundTruthMap map(s.truth);
    const TruthLimits limits;  // radius 0.5, margin 0.25, 0.10 m obstacles
    // The pallet's near edge is at y = -0.2. A disc centred at y = 0.4 ends 0.1 m short of it, so
    // the pallet (0.14 m) stands inside the margin, about 0.6 m from the centre.
    const DiscTruth near = map.judgeDisc(placeOf(map, s.truth, 0, 0.4), limits);
    EXPECT_TRUE(near.in_view);
    EXPECT_TRUE(near.flat);
    EXPECT_TRUE(near.level);
    EXPECT_FALSE(near.margin_clear);
    EXPECT_NEAR(near.obstacle_height_m, 0.14, 0.01);
    EXPECT_NEAR(near.obstacle_distance_m, 0.6, 0.04);
    EXPECT_EQ(s.truth.objects[static_cast<std::size_t>(near.obstacle_object)].name, "pallet");
    EXPECT_NE(near.describe(s.truth).find("obstacle: pallet"), std::string::npos) << near.describe(s.truth);
    // At y = 0.6 the margin ends at y = -0.15, clear of the pallet.
    const DiscTruth far = map.judgeDisc(placeOf(map, s.truth, 0, 0.6), limits);
    EXPECT_TRUE(far.clear()) << far.describe(s.truth);
    // A lower pallet than the obstacle limit would not count.
    TruthLimits tall = limits;
    tall.max_obstacle_m = 0.2;
    EXPECT_TRUE(map.judgeDisc(placeOf(map, s.truth, 0, 0.4), tall).clear());
}

TEST(GroundTruthMap, PlateauTopIsClearOnlyWhenAnySurfaceCounts) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    spec.camera_height_m = 4.0;  // the whole step (1.4 x 1.68 m, 0.15 m high, centred at 1.5, -0.96) in view
    const SyntheticScene s = makeScene(spec);
    const GroundTruthMap map(s.truth);
    TruthLimits limits;
    const DiscTruth on_ground_only = map.judgeDisc(placeOf(map, s.truth, 1.5, -0.96), limits);
    EXPECT_TRUE(on_ground_only.flat);
    EXPECT_TRUE(on_ground_only.level);
    EXPECT_TRUE(on_ground_only.margin_clear);  // the plateau's edge drops; nothing rises
    EXPECT_FALSE(on_ground_only.on_ground);
    EXPECT_FALSE(on_ground_only.clear());
    EXPECT_NE(on_ground_only.describe(s.truth).find("on step, not the ground"), std::string::npos)
        << on_ground_only.describe(s.truth);
    limits.ground_only = false;
    EXPECT_TRUE(map.judgeDisc(placeOf(map, s.truth, 1.5, -0.96), limits).clear());
}

TEST(GroundTruthMap, SteepGroundHasNoClearDisc) {
    SynthSpec spec = test::flatGround();
    spec.ground_tilt_deg = 32.0;
    const SyntheticScene s = makeScene(spec);
    const GroundTruthMap map(s.truth);
    const DiscTruth d = map.judgeDisc(placeOf(map, s.truth, 0, 0), TruthLimits{});
    EXPECT_FALSE(d.level);
    EXPECT_NEAR(d.max_slope_deg, 32.0, 0.1);
    EXPECT_TRUE(d.flat);  // one plane: the slope is the hazard, not a step
    EXPECT_TRUE(map.findClearDiscs(TruthLimits{}).empty());
    TruthLimits lenient;
    lenient.max_slope_deg = 35.0;
    EXPECT_FALSE(map.findClearDiscs(lenient).empty());
}

TEST(GroundTruthMap, BadLimitsNameTheFlag) {
    TruthLimits limits;
    limits.vehicle_radius_m = 0;
    try {
        limits.check();
        FAIL() << "no error";
    } catch (const OptionsError& e) {
        EXPECT_NE(std::string(e.what()).find("--vehicle-radius"), std::string::npos);
    }
    // --max-slope has the analysis's range: 90 passes both checks, more than 90 neither.
    limits = TruthLimits{};
    limits.max_slope_deg = 90;
    EXPECT_NO_THROW(limits.check());
    AnalysisOptions analysis;
    analysis.max_slope_deg = 90;
    EXPECT_NO_THROW(analysis.check());
    limits.max_slope_deg = analysis.max_slope_deg = 90.5;
    EXPECT_THROW(limits.check(), OptionsError);
    EXPECT_THROW(analysis.check(), OptionsError);
}

}  // namespace
}  // namespace landsite
