#include "landsite/synth/SceneCaster.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "common/StandingObject.h"
#include "landsite/core/Error.h"
#include "landsite/core/Units.h"
#include "landsite/synth/SceneLayout.h"

namespace landsite::synth {
namespace {

using test::groundBelow;

TEST(SceneCaster, RaysHitTheNearestSurface) {
    std::vector<SceneObject> objects{groundBelow(2.0)};
    // A box 0.2 m tall standing at x = 0.5; a wedge at x = -0.5 rising 0.3 m along +x; a half barrel
    // of radius 0.25 at y = 0.6.
    objects.push_back(test::standingObject(1, SurfaceLabel::Box, "box", {0.5, 0, 1.9}, {0.2, 0.2, 0.2}));
    objects.push_back(test::standingObject(2, SurfaceLabel::Ramp, "wedge", {-0.5, 0, 2.0}, {0.4, 0.2, 0.3}));
    objects.push_back(test::standingObject(3, SurfaceLabel::Barrel, "half_cylinder", {0, 0.6, 2.0}, {0.5, 0.5, 0.25}));
    const SceneCaster caster(objects);
    const Eigen::Vector3d eye = Eigen::Vector3d::Zero();

    auto g = caster.nearest(eye, Eigen::Vector3d(0, 0, 1));
    ASSERT_TRUE(g);
    EXPECT_EQ(g->object, 0);
    EXPECT_NEAR(g->t, 2.0, 1e-9);
    EXPECT_NEAR(g->normal.z(), -1.0, 1e-9);

    auto box = caster.nearest(eye, Eigen::Vector3d(0.5 / 1.8, 0, 1));  // towards the box's top centre
    ASSERT_TRUE(box);
    EXPECT_EQ(box->object, 1);
    EXPECT_NEAR(box->t, 1.8, 1e-9);

    // The wedge's top at its middle is 0.15 m up, sloped atan(0.3 / 0.4) = 36.87 degrees.
    auto wedge = caster.nearest(eye, Eigen::Vector3d(-0.5 / 1.85, 0, 1));
    ASSERT_TRUE(wedge);
    EXPECT_EQ(wedge->object, 2);
    EXPECT_NEAR(wedge->t, 1.85, 1e-6);
    EXPECT_NEAR(degrees(std::acos(-wedge->normal.normalized().z())), degrees(std::atan(0.3 / 0.4)), 1e-6);

    // The barrel's crest is r above the ground.
    auto barrel = caster.nearest(eye, Eigen::Vector3d(0, 0.6 / 1.75, 1));
    ASSERT_TRUE(barrel);
    EXPECT_EQ(barrel->object, 3);
    EXPECT_NEAR(barrel->t, 1.75, 1e-6);

    // From another eye the same box top point is hit where it is.
    const Eigen::Vector3d side_eye(-0.12, 0, 0), side_direction((0.5 + 0.12) / 1.8, 0, 1);
    auto side = caster.nearest(side_eye, side_direction);
    ASSERT_TRUE(side);
    EXPECT_EQ(side->object, 1);
    EXPECT_NEAR((side_eye + side->t * side_direction).x(), 0.5, 1e-9);

    // Looking up, away from everything.
    EXPECT_FALSE(caster.nearest(eye, Eigen::Vector3d(0, 0, -1)));
}

// The bounding spheres only skip work: every ray finds what trying every solid finds, from the
// reference camera and from eyes beside and above it, over a cluttered and a tilted preset.
TEST(SceneCaster, SkipsNothingThatTryingEverySolidWouldHit) {
    for (const SynthSceneKind kind : {SynthSceneKind::Obstacles, SynthSceneKind::Pallet, SynthSceneKind::Overhang}) {
        SynthSpec spec;
        spec.scene = kind;
        spec.seed = 7;
        spec.tilt_deg = kind == SynthSceneKind::Pallet ? 21.29 : 0.0;
        const SceneLayout layout = buildLayout(spec);
        const SceneCaster caster(layout.solids, layout.objects);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> across(-0.9, 0.9), eye_x(-0.5, 0.5);
        int hits = 0, objects_hit = 0;
        for (int k = 0; k < 20000; ++k) {
            const Eigen::Vector3d eye(eye_x(rng), eye_x(rng), k % 2 ? 0.0 : -0.3);
            const Eigen::Vector3d direction(across(rng), across(rng), 1.0);
            double best = std::numeric_limits<double>::infinity();
            int id = -1;
            for (std::size_t s = 0; s < layout.solids.size(); ++s)
                if (const auto hit = layout.solids[s].intersect(eye, direction); hit && hit->t < best) {
                    best = hit->t;
                    id = static_cast<int>(s);
                }
            const auto hit = caster.nearest(eye, direction);
            ASSERT_EQ(hit.has_value(), id >= 0) << toString(kind) << " ray " << k;
            if (!hit) continue;
            ASSERT_EQ(hit->object, id) << toString(kind) << " ray " << k;
            ASSERT_EQ(hit->t, best);
            ++hits;
            objects_hit += id > 0;
        }
        EXPECT_GT(hits, 19000) << toString(kind);
        EXPECT_GT(objects_hit, 200) << toString(kind);  // the rays reach the objects, not only the ground
    }
}

TEST(SceneCaster, UnknownShapesAreRefused) {
    SceneObject cone = groundBelow(1.0);
    cone.shape = "cone";
    EXPECT_THROW(SceneCaster({cone}), InputError);
}

}  // namespace
}  // namespace landsite::synth
