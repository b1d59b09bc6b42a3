// The footprint at every position of an elevation map made by hand: the plane and its slope, the
// deviations and their noise, obstructions and the margin, p_safe, and the sites' own check.
#include "landsite/analysis/FootprintMap.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "HandMadeMaps.h"
#include "landsite/analysis/LandingSites.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {


TEST(FootprintMap, NormalQuantileInvertsTheCdf) {
    for (const double x : {-6.0, -3.2, -1.0, 0.0, 0.4, 2.5, 5.0}) EXPECT_NEAR(normalQuantile(normalCdf(x)), x, 1e-7);
    EXPECT_NEAR(normalQuantile(0.975), 1.959964, 1e-6);
    // One point: the plain quantile; more points push the second highest's bound up.
    EXPECT_NEAR(secondHighestQuantile(1, 1e-5), normalQuantile(1 - 1e-5), 1e-9);
    EXPECT_NEAR(secondHighestQuantile(2, 0.01), -normalQuantile(0.1), 1e-9);  // C(2,2) p^2 = 0.01
    EXPECT_LT(secondHighestQuantile(10, 1e-5), secondHighestQuantile(100, 1e-5));
}

TEST(FootprintMap, ATiltedPlaneHasItsSlopeEverywhere) {
    const double tilt = std::tan(radians(10.0));
    const ElevationMap m = makeMap(60, 50, 0.05, [&](double u, double v) { return tilt * (0.6 * u + 0.8 * v); });
    const FootprintMap f = evaluateFootprints(m, vehicle());
    EXPECT_EQ(f.window, 10);
    for (std::size_t k = 0; k < f.size(); ++k) {
        ASSERT_TRUE(f.has_plane[k]);
        EXPECT_NEAR(f.slope_deg[k], 10.0, 1e-3);
        EXPECT_NEAR(f.gradient_u[k], 0.6 * tilt, 1e-4);
        EXPECT_NEAR(f.gradient_v[k], 0.8 * tilt, 1e-4);
        EXPECT_NEAR(f.deviation_m[k], 0.0, 1e-5);
        EXPECT_EQ(f.reasons[k] & ~kMapUnknown, 0) << k;
    }
    // 35 degrees is too steep for the default 25: steep everywhere, p_safe nil.
    const double steep = std::tan(radians(35.0));
    const FootprintMap g = evaluateFootprints(makeMap(60, 50, 0.05, [&](double u, double) { return steep * u; }), vehicle());
    for (std::size_t k = 0; k < g.size(); ++k) {
        EXPECT_TRUE(g.reasons[k] & kMapSteep);
        EXPECT_LT(g.p_safe[k], 1e-6);
    }
}

TEST(FootprintMap, NoiseThatMatchesTheModelLeavesLevelGroundSafe) {
    std::mt19937 rng(3);
    const ElevationMap m = makeMap(80, 60, 0.05, [](double, double) { return 0.0; }, 0.04, 40, &rng);
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    // The deviations scatter as the model says: no scaling.
    EXPECT_LT(f.noise_scale, 1.15);
    int blocked = 0;
    for (std::size_t k = 0; k < f.size(); ++k) blocked += f.reasons[k] != 0;
    EXPECT_EQ(blocked, 0);
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    EXPECT_GE(sites.front().p_safe, o.confidence);
    EXPECT_LT(sites.front().slope_deg, 1.0);
    EXPECT_GT(sites.front().slope_sigma_deg, 0.0);
    EXPECT_LT(sites.front().deviation_m, 0.03);
    EXPECT_GT(sites.front().deviation_sigma_m, 0.0);
    EXPECT_DOUBLE_EQ(sites.front().unknown_share, 0.0);
    // Sites are distinct places, each with the vehicle's room.
    for (std::size_t a = 0; a < sites.size(); ++a) {
        EXPECT_GE(sites[a].clearance_m, o.vehicle_radius_m);
        for (std::size_t b = a + 1; b < sites.size(); ++b)
            EXPECT_GE((sites[a].ground - sites[b].ground).norm(), 2 * o.vehicle_radius_m);
    }
}

TEST(FootprintMap, NoiseLargerThanTheModelIsMeasuredAndCounted) {
    // Means that scatter three times their stated sigma (a matcher's streaks): the scene's own
    // scale finds it, and p_safe judges the map with it.
    std::mt19937 rng(4);
    ElevationMap m = makeMap(80, 60, 0.05, [](double, double) { return 0.0; }, 0.04, 40, &rng);
    for (float& s : m.mean_sigma_m) s /= 3.0f;
    const FootprintMap f = evaluateFootprints(m, vehicle());
    EXPECT_NEAR(f.noise_scale, 3.0, 0.3);
}

TEST(FootprintMap, AnObstacleIsFoundAndKeepsSitesBeyondTheMargin) {
    // Level ground with a 0.3 x 0.3 m box 0.2 m high at (1, 0.5).
    auto ground = [](double u, double v) { return std::abs(u - 1.0) < 0.15 && std::abs(v - 0.5) < 0.15 ? 0.2 : 0.0; };
    const ElevationMap m = makeMap(100, 80, 0.05, ground, 0.01);
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    const std::size_t top = static_cast<std::size_t>(m.indexAt(Vector2d(1.0, 0.5)));
    EXPECT_TRUE(f.reasons[top] & kMapObstruction);
    EXPECT_NEAR(f.deviation_m[top], 0.2, 0.02);  // the robust plane stays on the ground
    // The ground 0.4 m from the box's side is not uneven: the box does not drag the plane.
    const std::size_t beside = static_cast<std::size_t>(m.indexAt(Vector2d(1.55, 0.5)));
    EXPECT_EQ(f.reasons[beside], 0);
    EXPECT_NEAR(f.deviation_m[beside], 0.0, 0.005);
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    for (const LandingSite& s : sites) {
        // The box's nearest point is at least radius + margin from the centre.
        const double du = std::max(0.0, std::abs(s.ground.x() - 1.0) - 0.15);
        const double dv = std::max(0.0, std::abs(s.ground.y() - 0.5) - 0.15);
        EXPECT_GE(std::hypot(du, dv), o.vehicle_radius_m + o.margin_m) << s.ground.transpose();
    }
}

TEST(FootprintMap, APlateauIsNotGroundAndABlurredEdgeIsCaughtByTheSitesOwnPlane) {
    // A 0.15 m plateau over the half u > 0.5: off the ground the flood reaches.
    const ElevationMap m = makeMap(100, 60, 0.05, [](double u, double) { return u > 0.5 ? 0.15 : 0.0; }, 0.01);
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    const std::size_t on_top = static_cast<std::size_t>(m.indexAt(Vector2d(1.8, 0.0)));
    EXPECT_TRUE(f.reasons[on_top] & kMapOffGround);
    // A ramp rising 0.095 m over 0.2 m to a 0.095 m top: each cell within the limits of its own
    // plane, but for a site 0.7 m before the top, 0.095 m plus its noise over the site's plane
    // within the margin is an obstruction.
    const ElevationMap ramp = makeMap(100, 60, 0.05, [](double u, double) {
        return u < 0.5 ? 0.0 : u < 0.7 ? 0.475 * (u - 0.5) : 0.095;
    }, 0.05, 20);
    const FootprintMap r = evaluateFootprints(ramp, o);
    for (std::size_t k = 0; k < r.size(); ++k) EXPECT_FALSE(r.reasons[k] & kMapObstruction) << k;
    const int x = static_cast<int>(std::lround((0.0 - ramp.origin.x()) / ramp.resolution_m));
    const int y = ramp.height / 2;
    const SiteCheck check = checkSite(ramp, r, x, y, o);
    EXPECT_FALSE(check.ok);
    EXPECT_TRUE(check.reasons & kMapObstruction);
    // Far from it the same ground passes.
    const SiteCheck far = checkSite(ramp, r, x - 12, y, o);
    EXPECT_TRUE(far.ok) << int(far.reasons) << " " << far.p_safe;
}

TEST(FootprintMap, UnknownGroundAndTheViewsEdgeKeepTheDiscAway) {
    ElevationMap m = makeMap(80, 60, 0.05, [](double, double) { return 0.0; });
    // A hole of 0.3 m radius about the origin: no points.
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            if (m.centre(x, y).norm() < 0.3) m.count[m.index(x, y)] = 0;
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    for (const LandingSite& s : sites) {
        EXPECT_GE(s.ground.norm() - 0.3, o.vehicle_radius_m - 0.03) << s.ground.transpose();
        // And the disc stays on the map.
        EXPECT_LE(std::abs(s.ground.x()) + o.vehicle_radius_m, 0.5 * m.width * m.resolution_m + 1e-9);
        EXPECT_LE(std::abs(s.ground.y()) + o.vehicle_radius_m, 0.5 * m.height * m.resolution_m + 1e-9);
    }
}

TEST(FootprintMap, PSafeFallsAsTheNoiseGrows) {
    auto best = [](double point_sigma) {
        std::mt19937 rng(7);
        const ElevationMap m = makeMap(60, 60, 0.05, [](double, double) { return 0.0; }, point_sigma, 25, &rng);
        const FootprintMap f = evaluateFootprints(m, vehicle());
        return f.p_safe[m.index(30, 30)];
    };
    const float quiet = best(0.02), noisy = best(0.2), noisier = best(0.3);
    EXPECT_GT(quiet, 0.999f);
    EXPECT_LT(noisy, quiet);
    EXPECT_LT(noisier, noisy);
    EXPECT_LT(noisier, 0.9f);
}

}  // namespace
}  // namespace landsite
