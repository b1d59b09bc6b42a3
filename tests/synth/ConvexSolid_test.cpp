#include "landsite/synth/ConvexSolid.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/StandingObject.h"
#include "landsite/core/Error.h"

namespace landsite::synth {
namespace {

// The box [-0.5, 0.5] x [-0.5, 0.5] x [2, 3]: six half spaces.
ConvexSolid unitBoxAtDepthTwo() {
    std::vector<HalfSpace> planes;
    const Eigen::Vector3d centre(0, 0, 2.5);
    for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        a[k] = 1.0;
        planes.push_back(HalfSpace::through(a, centre + 0.5 * a));
        planes.push_back(HalfSpace::through(-a, centre - 0.5 * a));
    }
    std::vector<Eigen::Vector3d> hull;
    for (double x : {-0.5, 0.5})
        for (double y : {-0.5, 0.5})
            for (double z : {2.0, 3.0}) hull.emplace_back(x, y, z);
    return ConvexSolid(7, planes, std::nullopt, hull);
}

TEST(ConvexSolid, RayEntersABoxThroughTheFaceFacingTheCamera) {
    const ConvexSolid box = unitBoxAtDepthTwo();
    const auto hit = box.intersect({0.1, -0.2, 1.0});
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 2.0);
    EXPECT_NEAR((hit->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    EXPECT_EQ(box.objectId(), 7);
}

TEST(ConvexSolid, SlantedRayEntersThroughTheSideFace) {
    // The box [1, 2] x [-0.5, 0.5] x [2, 3] beside the optical axis: its x = 1 face faces the camera.
    std::vector<HalfSpace> planes{
        HalfSpace::through({1, 0, 0}, {2, 0, 0}), HalfSpace::through({-1, 0, 0}, {1, 0, 0}),
        HalfSpace::through({0, 1, 0}, {0, 0.5, 0}), HalfSpace::through({0, -1, 0}, {0, -0.5, 0}),
        HalfSpace::through({0, 0, 1}, {0, 0, 3}), HalfSpace::through({0, 0, -1}, {0, 0, 2})};
    const ConvexSolid box(2, planes);
    // x / z = 0.45: x = 0.9 at z = 2 (short of the top), x = 1 at z = 1 / 0.45, inside [2, 3].
    const auto side = box.intersect({0.45, 0.0, 1.0});
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->t, 1.0 / 0.45, 1e-12);
    EXPECT_NEAR((side->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
    // x / z = 0.6: x = 1.2 at z = 2, so the top is entered.
    const auto top = box.intersect({0.6, 0.0, 1.0});
    ASSERT_TRUE(top);
    EXPECT_DOUBLE_EQ(top->t, 2.0);
    EXPECT_NEAR((top->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    // x / z = 0.3: x reaches only 0.9 at z = 3: a miss.
    EXPECT_FALSE(box.intersect({0.3, 0.0, 1.0}));
}

TEST(ConvexSolid, HalfSpaceBehindTheCameraIsMissed) {
    const ConvexSolid ground(0, {HalfSpace::through({0, 0, -1}, {0, 0, 2.44})});
    const auto hit = ground.intersect({0.3, 0.2, 1.0});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.44, 1e-12);
    // The same plane behind the camera (z = -1) is never hit by a forward ray.
    const ConvexSolid behind(0, {HalfSpace::through({0, 0, 1}, {0, 0, -1.0})});
    EXPECT_FALSE(behind.intersect({0.0, 0.0, 1.0}));
}

TEST(ConvexSolid, HalfCylinderIsHitOnItsCurvedSurface) {
    // Axis along x on the plane z = 3, radius 0.5, the half toward the camera (z <= 3).
    const Eigen::Vector3d origin(0, 0, 3.0), axis(1, 0, 0);
    const ConvexSolid barrel(1,
                             {HalfSpace::through(axis, origin + axis), HalfSpace::through(-axis, origin - axis),
                              HalfSpace::through({0, 0, 1}, origin)},
                             InfiniteCylinder{origin, axis, 0.5});
    // Straight down the middle: the crest at z = 2.5, normal toward the camera.
    auto hit = barrel.intersect({0, 0, 1});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.5, 1e-12);
    EXPECT_NEAR((hit->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    // A ray in the y-z plane: solve (t*s)^2 + (t - 3)^2 = 0.25 for the nearer root.
    const double s = 0.1;
    const double a = s * s + 1, b = -6, c = 9 - 0.25;
    const double t = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
    hit = barrel.intersect({0, s, 1});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, t, 1e-12);
    EXPECT_NEAR(hit->normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(hit->normal.y() / hit->normal.z(), (t * s) / (t - 3.0), 1e-9);
    // Past the end cap: x / z = 0.5 leaves the slab x <= 1 at z = 2, before the curved surface
    // begins at z = 2.5.
    EXPECT_FALSE(barrel.intersect({0.5, 0, 1}));
}

TEST(ConvexSolid, PixelRectCoversTheProjection) {
    StereoCamera camera;
    const ConvexSolid box = unitBoxAtDepthTwo();
    const PixelRect r = box.pixelRect(camera);
    // The near face spans x in [-0.5, 0.5] at z = 2: columns cx -+ f/4.
    EXPECT_LE(r.j0, static_cast<int>(camera.cx - camera.focal_px / 4));
    EXPECT_GE(r.j1, static_cast<int>(camera.cx + camera.focal_px / 4));
    EXPECT_LE(r.j1, static_cast<int>(camera.cx + camera.focal_px / 4) + 3);
    EXPECT_TRUE(r.contains(240, 320));
    EXPECT_FALSE(r.contains(5, 5));
    const ConvexSolid unbounded(0, {HalfSpace::through({0, 0, -1}, {0, 0, 2})});
    const PixelRect all = unbounded.pixelRect(camera);
    EXPECT_TRUE(all.contains(0, 0));
    EXPECT_TRUE(all.contains(camera.height - 1, camera.width - 1));
}

TEST(ConvexSolid, RayFromAnotherEyeMeetsTheSamePoint) {
    const ConvexSolid box = unitBoxAtDepthTwo();
    // The near face's point (0.1, -0.2, 2), seen from the centre and from 0.12 m to the left.
    const Eigen::Vector3d point(0.1, -0.2, 2.0), eye(-0.12, 0.0, 0.0);
    const auto hit = box.intersect(eye, point - eye);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 1.0, 1e-12);
    EXPECT_NEAR((hit->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    // Looking away from the box, from beside it, misses it.
    EXPECT_FALSE(box.intersect(eye, eye - point));
    // From inside the box the entry is behind the eye: a miss.
    EXPECT_FALSE(box.intersect(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(0, 0, 1)));
}

// An object standing on the ground 2 m below the camera, its local z up (toward the camera).
SceneObject standing(const std::string& shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
    return test::standingObject(3, SceneObject{}.label, shape, centre, size);
}

TEST(ConvexSolid, SolidOfAnObjectHasItsShape) {
    const auto ground = solidOf(standing("plane", {0, 0, 2.0}, Eigen::Vector3d::Zero())).intersect({0.3, 0.1, 1});
    ASSERT_TRUE(ground);
    EXPECT_NEAR(ground->t, 2.0, 1e-12);
    EXPECT_NEAR((ground->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);

    const ConvexSolid box = solidOf(standing("box", {0.5, 0, 1.9}, {0.2, 0.2, 0.2}));
    EXPECT_EQ(box.objectId(), 3);
    const auto top = box.intersect({0.5 / 1.8, 0, 1});
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->t, 1.8, 1e-12);

    // Rising 0.3 m over its 0.4 m along x: the top is sloped atan(0.3 / 0.4), 0.15 m up mid-way.
    const auto wedge = solidOf(standing("wedge", {-0.5, 0, 2.0}, {0.4, 0.2, 0.3})).intersect({-0.5 / 1.85, 0, 1});
    ASSERT_TRUE(wedge);
    EXPECT_NEAR(wedge->t, 1.85, 1e-12);
    EXPECT_NEAR(std::acos(-wedge->normal.z()), std::atan(0.3 / 0.4), 1e-12);

    // Lying along x, radius 0.25: the crest is 0.25 m up.
    const auto barrel = solidOf(standing("half_cylinder", {0, 0.6, 2.0}, {0.5, 0.5, 0.25})).intersect({0, 0.6 / 1.75, 1});
    ASSERT_TRUE(barrel);
    EXPECT_NEAR(barrel->t, 1.75, 1e-12);
    EXPECT_NEAR((barrel->normal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
}

TEST(ConvexSolid, SolidOfAnUnknownShapeIsRefused) {
    SceneObject cone;
    cone.shape = "cone";
    EXPECT_THROW(solidOf(cone), InputError);
}

}  // namespace
}  // namespace landsite::synth
