// The footprint at every position of an elevation map made by hand: the plane and its slope, the
// deviations and their noise, obstructions and the margin, p_safe, and the sites' own check.
#include "landsite/analysis/FootprintMap.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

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


TEST(FootprintMap, AnObstructionsSliverInTheNextCellIsKeptOutOfTheMargin) {
    // A wall of debris 0.115 m high (just over the limit) along the column u = 0, seen as from high
    // up (a mean of 7 points of 6 cm sigma each: 2.3 cm). Its edge covers 55 % of the next column
    // (to u = 0.0525), which raises that column's mean by 0.063 m: under three of its sigmas, so
    // nothing there says it is part of the wall. The ground beyond is a band narrow enough that
    // every site crowds the margin.
    const int w = 38;  // u from -0.5 to 1.35 m
    const double point_sigma = 0.06, wall = 0.115, share = 0.55;
    ElevationMap m = makeMap(w, 80, 0.05, [](double, double) { return 0.0; }, point_sigma, 7);
    m.origin.x() = -0.5;
    auto raise = [&](int x, double z) {  // as makeMap makes a cell
        for (int y = 0; y < m.height; ++y) {
            const std::size_t k = m.index(x, y);
            m.mean_m[k] = static_cast<float>(z);
            m.min_m[k] = static_cast<float>(z - 2 * point_sigma);
            m.second_m[k] = static_cast<float>(z + 2 * point_sigma);
            m.max_m[k] = static_cast<float>(z + 2.5 * point_sigma);
        }
    };
    raise(10, wall);          // u = 0
    raise(11, share * wall);  // u = 0.05: the sliver
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    ASSERT_TRUE(f.reasons[m.index(10, 40)] & kMapObstruction);
    ASSERT_FALSE(f.reasons[m.index(11, 40)] & kMapObstruction);  // its mean does not tell
    // The sliver's column alone lets the wall reach 4 of its sigmas over the wall's rise into it.
    const double spill = obstructionSpillCells(f, 10, 40, o.max_obstacle_m);
    EXPECT_GE(spill, 4 * f.deviation_sigma_m[m.index(11, 40)] / f.rise_m[m.index(10, 40)] - 1e-6);
    EXPECT_LT(spill, 1.0);
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    const double reach = 0.025 + share * 0.05;
    for (const LandingSite& s : sites) EXPECT_GE(s.ground.x() - reach, o.vehicle_radius_m + o.margin_m) << s.ground.transpose();
}

TEST(FootprintMap, AColumnOfFewPointsIsAnObstructionOnlyWhereItsNoiseCouldNotRaiseIt) {
    // Level ground, each cell's mean from 50 points of 1 cm; two cells 12 cm above it. One is seen
    // by 50 points (its mean's sigma 1.4 mm: surely an obstacle). The other by one point of 6 cm, as
    // a sparse patch at 4.5 m is: flat ground reads 12 cm there about once in 40.
    ElevationMap m = makeMap(100, 80, 0.05, [](double, double) { return 0.0; }, 0.01);
    const std::size_t dense = static_cast<std::size_t>(m.indexAt(Vector2d(-1.5, -1.0)));
    const std::size_t sparse = static_cast<std::size_t>(m.indexAt(Vector2d(1.0, 0.5)));
    for (const std::size_t k : {dense, sparse}) m.mean_m[k] = m.min_m[k] = m.second_m[k] = m.max_m[k] = 0.12f;
    m.count[sparse] = 1;
    m.mean_sigma_m[sparse] = m.point_sigma_m[sparse] = 0.06f;
    m.spread_m[sparse] = 0.0f;
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    EXPECT_TRUE(f.reasons[dense] & kMapObstruction);
    EXPECT_GT(f.rise_m[sparse], o.max_obstacle_m);
    // Noise alone passes the limit with a chance far over kColumnFalseAlarm: not an obstruction,
    // so no obstacle distance and no margin is measured from it.
    EXPECT_FALSE(f.reasons[sparse] & kMapObstruction);
    const std::size_t next = static_cast<std::size_t>(m.indexAt(Vector2d(1.05, 0.5)));
    EXPECT_FALSE(f.reasons[next] & kMapObstruction);
    // But it is not known to be clear: no disc over it is safe, and no site has it within its
    // margin, where what rises over the limit is taken for an obstacle.
    EXPECT_LT(f.p_safe[sparse], o.confidence);
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    const double reach = o.vehicle_radius_m + o.margin_m;
    for (const LandingSite& s : sites) {
        EXPECT_GE((s.ground - m.centre(static_cast<int>(sparse % m.width), static_cast<int>(sparse / m.width))).norm(),
                  reach) << s.ground.transpose();
        EXPECT_GE((s.ground - Vector2d(-1.5, -1.0)).norm(), reach) << s.ground.transpose();
    }
    // Beside unseen ground, though, the uncertain rise may be the edge of what is hidden there (a
    // patch's edge is seen by few points for that very reason): it is carried into the unseen
    // cells as far as the margin, as an obstruction is (and then, seen by one point where its
    // neighbours have fifty, it counts as part of what it touches).
    for (double u = 1.05; u < 1.5; u += 0.05) m.count[static_cast<std::size_t>(m.indexAt(Vector2d(u, 0.5)))] = 0;
    const FootprintMap hidden = evaluateFootprints(m, o);
    EXPECT_TRUE(hidden.reasons[next] & kMapObstruction);
    EXPECT_TRUE(hidden.reasons[static_cast<std::size_t>(m.indexAt(Vector2d(1.25, 0.5)))] & kMapObstruction);
    EXPECT_FALSE(hidden.reasons[static_cast<std::size_t>(m.indexAt(Vector2d(1.45, 0.5)))] & kMapObstruction);
    EXPECT_TRUE(hidden.reasons[sparse] & kMapObstruction);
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

TEST(FootprintMap, ANoisyCellOfAPlateauDoesNotMakeItGround) {
    // A 0.15 m plateau 2 m square on level ground, mapped at 3 cm for a 0.3 m vehicle, where one
    // of its cells (few points) reads 0.125 +- 0.017 m: within max_obstacle of the ground's plane
    // by its noise, though not beyond it.
    ElevationMap m = makeMap(140, 140, 0.03, [](double u, double v) {
        return std::abs(u) < 1.0 && std::abs(v) < 1.0 ? 0.15 : 0.0;
    }, 0.01);
    const std::size_t noisy = static_cast<std::size_t>(m.indexAt(Vector2d(0.0, 0.0)));
    m.mean_m[noisy] = 0.125f;
    m.mean_sigma_m[noisy] = 0.017f;
    const AnalysisOptions o = vehicle(0.3);
    const FootprintMap f = evaluateFootprints(m, o);
    EXPECT_TRUE(f.reasons[noisy] & kMapOffGround);
    EXPECT_TRUE(f.reasons[m.indexAt(Vector2d(0.4, 0.3))] & kMapOffGround);
    EXPECT_EQ(f.reasons[m.indexAt(Vector2d(1.6, 0.0))], 0);  // the ground beside it stays ground
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    ASSERT_FALSE(sites.empty());
    for (const LandingSite& s : sites)
        EXPECT_FALSE(std::abs(s.ground.x()) < 1.0 && std::abs(s.ground.y()) < 1.0) << s.ground.transpose();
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

// The robust fit refits only the planes whose square holds a cell that changed side; this fits
// every square on every pass, directly (least squares on the square's kept cells, no summed-area
// tables), and must give the same planes. The map has what makes cells change side at each limit:
// a box over max_obstacle, a bump between max_step / 2 and max_step, a slight tilt and noise.
TEST(FootprintMap, TheRobustPlanesAreThoseOfRefittingEverySquareOnEveryPass) {
    std::mt19937 rng(11);
    auto ground = [](double u, double v) {
        double h = 0.02 * u - 0.01 * v;
        if (std::abs(u - 0.6) < 0.2 && std::abs(v - 0.3) < 0.15) h += 0.2;
        if (std::hypot(u + 0.8, v + 0.5) < 0.12) h += 0.04;
        return h;
    };
    const ElevationMap m = makeMap(80, 70, 0.05, ground, 0.02, 30, &rng);
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    const int k = f.window, w = m.width, h = m.height;
    ASSERT_EQ(k, 10);
    const double min_cells = 0.25 * (2 * k + 1) * (2 * k + 1);

    struct Plane {
        bool ok = false;
        double height = 0, var = 0, gx = 0, gy = 0;
    };
    auto fit = [&](const std::vector<std::uint8_t>& use, int cx, int cy) {
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        std::vector<Eigen::Vector4d> rows;  // 1, dx, dy, h
        for (int y = std::max(0, cy - k); y <= std::min(h - 1, cy + k); ++y)
            for (int x = std::max(0, cx - k); x <= std::min(w - 1, cx + k); ++x)
                if (use[m.index(x, y)]) rows.emplace_back(1.0, x - cx, y - cy, m.mean_m[m.index(x, y)]);
        Plane p;
        const double n = static_cast<double>(rows.size());
        if (n < std::max(min_cells, 6.0)) return p;
        for (const Eigen::Vector4d& r : rows) {
            normal += r.head<3>() * r.head<3>().transpose();
            rhs += r.head<3>() * r[3];
        }
        const Eigen::Vector3d beta = normal.ldlt().solve(rhs);
        double rss = 0;
        for (const Eigen::Vector4d& r : rows) rss += std::pow(r[3] - r.head<3>().dot(beta), 2);
        const double s2 = rss / std::max(1.0, n - 3);
        p.ok = true;
        p.height = beta[0];
        p.gx = beta[1];
        p.gy = beta[2];
        p.var = s2 * normal.inverse()(0, 0);
        return p;
    };
    std::vector<std::uint8_t> inlier(m.size());
    for (std::size_t c = 0; c < m.size(); ++c) inlier[c] = m.known(c) ? 1 : 0;
    std::vector<Plane> planes(m.size());
    auto fitEvery = [&] {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) planes[m.index(x, y)] = fit(inlier, x, y);
    };
    fitEvery();
    int flips = 0;
    for (const double limit : {o.max_obstacle_m, 0.5 * o.max_obstacle_m, 0.5 * o.max_step_m, 0.5 * o.max_step_m}) {
        for (std::size_t c = 0; c < m.size(); ++c) {
            if (!m.known(c)) continue;
            std::uint8_t side = 1;  // a cell without a plane is kept
            if (planes[c].ok) {
                const double e = m.mean_m[c] - planes[c].height;
                const double sigma = std::sqrt(double(m.mean_sigma_m[c]) * m.mean_sigma_m[c] + planes[c].var);
                side = std::abs(e) <= std::max(limit, 3.0 * sigma) ? 1 : 0;
            }
            flips += side != inlier[c];
            inlier[c] = side;
        }
        fitEvery();
    }
    EXPECT_GT(flips, 50);  // the passes did move cells: the box's and the bump's
    int compared = 0;
    for (std::size_t c = 0; c < m.size(); ++c) {
        ASSERT_EQ(f.has_plane[c] != 0, planes[c].ok) << c;
        if (!planes[c].ok) continue;
        ++compared;
        EXPECT_NEAR(f.plane_height_m[c], planes[c].height, 1e-5) << c;
        EXPECT_NEAR(f.plane_sigma_m[c], std::sqrt(planes[c].var), 1e-5) << c;
        EXPECT_NEAR(f.gradient_u[c], planes[c].gx / m.resolution_m, 1e-4) << c;
        EXPECT_NEAR(f.gradient_v[c], planes[c].gy / m.resolution_m, 1e-4) << c;
    }
    EXPECT_EQ(compared, static_cast<int>(m.size()));
}

}  // namespace
}  // namespace landsite
