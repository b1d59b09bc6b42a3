// Why there is no site, on elevation maps made by hand: the nearest miss is the position that
// passes the most of findMapSites' tests, the best by the measure of the test it fails, and it
// carries the map cells that stop it.
#include "landsite/analysis/NearestMiss.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "HandMadeMaps.h"
#include "landsite/analysis/LandingSites.h"

namespace landsite {
namespace {

bool anySite(const ElevationMap& m, const FootprintMap& f, const AnalysisOptions& o) {
    std::vector<LandingSite> sites;
    findMapSites(m, f, GroundFrame{}, o, sites);
    return !sites.empty();
}

TEST(NearestMiss, WithoutAFootprintMapThereIsNone) {
    EXPECT_FALSE(findNearestMiss(ElevationMap{}, FootprintMap{}, GroundFrame{}, vehicle()));
}

TEST(NearestMiss, GroundTooSmallForTheVehicleFailsOnRoomAtItsRoomiestPlace) {
    // 0.8 m of level ground a side: the map's edge is never 0.5 m from anywhere.
    const ElevationMap m = makeMap(16, 16, 0.05, [](double, double) { return 0.0; });
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    ASSERT_FALSE(anySite(m, f, o));
    const auto miss = findNearestMiss(m, f, GroundFrame{}, o);
    ASSERT_TRUE(miss);
    EXPECT_EQ(miss->failed, SiteTest::Room);
    EXPECT_EQ(miss->clearance_m, *std::max_element(f.clearance_m.begin(), f.clearance_m.end()));
    EXPECT_LT(miss->clearance_m, o.vehicle_radius_m);
    EXPECT_LE(miss->ground.norm(), 0.1) << "the roomiest place of a square is its middle";
}

TEST(NearestMiss, PostsCloserThanTheMarginFailOnTheMarginAndAreItsBlockingCells) {
    // Posts 0.1 m square and 0.2 m high every 1.1 m: between four of them the ground is 0.72 m
    // from the nearest, room for the 0.5 m disc but not for its 0.25 m margin.
    auto posts = [](double u, double v) {
        const double du = std::remainder(u, 1.1), dv = std::remainder(v, 1.1);
        return std::abs(du) < 0.05 && std::abs(dv) < 0.05 ? 0.2 : 0.0;
    };
    const ElevationMap m = makeMap(110, 110, 0.05, posts);
    const AnalysisOptions o = vehicle();
    const FootprintMap f = evaluateFootprints(m, o);
    ASSERT_FALSE(anySite(m, f, o));
    const auto miss = findNearestMiss(m, f, GroundFrame{}, o);
    ASSERT_TRUE(miss);
    EXPECT_EQ(miss->failed, SiteTest::Margin);
    EXPECT_GE(miss->clearance_m, o.vehicle_radius_m);
    EXPECT_LT(miss->obstacle_distance_m, o.vehicle_radius_m + o.margin_m);
    for (std::size_t k = 0; k < f.size(); ++k)
        if (f.clearance_m[k] >= o.vehicle_radius_m) {
            EXPECT_LE(f.obstacle_distance_m[k], miss->obstacle_distance_m);
        }
    ASSERT_FALSE(miss->blocking.empty());
    for (const BlockingCell& c : miss->blocking) {
        EXPECT_TRUE(c.reasons & kMapObstruction) << "only obstructions block the margin";
        EXPECT_NEAR(c.height_m, 0.2, 1e-6) << "drawn on the post's top";
        EXPECT_LE((c.ground - miss->ground).norm(), o.vehicle_radius_m + o.margin_m + 0.05);
    }
}

TEST(NearestMiss, WhereEveryDiscHasRoomTheLikeliestIsTheMissAndTheNearerWinsATie) {
    const ElevationMap m = makeMap(100, 100, 0.05, [](double, double) { return 0.0; });
    const AnalysisOptions o = vehicle();
    FootprintMap f = evaluateFootprints(m, o);
    std::fill(f.p_safe.begin(), f.p_safe.end(), 0.5f);
    const std::size_t near = m.index(55, 50), far = m.index(30, 50);
    f.p_safe[near] = f.p_safe[far] = 0.9f;
    const auto miss = findNearestMiss(m, f, GroundFrame{}, o);
    ASSERT_TRUE(miss);
    EXPECT_EQ(miss->failed, SiteTest::Confidence);
    EXPECT_EQ(miss->x, 55);
    EXPECT_EQ(miss->y, 50);
    EXPECT_FLOAT_EQ(static_cast<float>(miss->p_safe), 0.9f);
    EXPECT_TRUE(miss->blocking.empty()) << "nothing on the map stops it: the noise does";
    f.p_safe[far] = 0.95f;
    EXPECT_EQ(findNearestMiss(m, f, GroundFrame{}, o)->x, 30) << "the likelier first, however far";
}

TEST(NearestMiss, ADiscFailingOnItsOwnPlaneCarriesTheCellsItsCheckFlags) {
    // FootprintMap_test's ramp: 0.095 m over the site's plane within its margin. Only that one
    // position is left roomy, so it is the miss.
    const ElevationMap ramp = makeMap(100, 60, 0.05, [](double u, double) {
        return u < 0.5 ? 0.0 : u < 0.7 ? 0.475 * (u - 0.5) : 0.095;
    }, 0.05, 20);
    const AnalysisOptions o = vehicle();
    FootprintMap f = evaluateFootprints(ramp, o);
    const int x = static_cast<int>(std::lround((0.0 - ramp.origin.x()) / ramp.resolution_m));
    const int y = ramp.height / 2;
    for (std::size_t k = 0; k < f.size(); ++k)
        if (k != ramp.index(x, y)) f.clearance_m[k] = 0.0f;
    ASSERT_FALSE(anySite(ramp, f, o));
    const auto miss = findNearestMiss(ramp, f, GroundFrame{}, o);
    ASSERT_TRUE(miss);
    EXPECT_EQ(miss->failed, SiteTest::OwnPlane);
    EXPECT_EQ(miss->x, x);
    EXPECT_TRUE(miss->own_plane_reasons & kMapObstruction);
    ASSERT_FALSE(miss->blocking.empty());
    for (const BlockingCell& c : miss->blocking)
        if (c.reasons & kMapObstruction) {
            EXPECT_GT(c.ground.x(), 0.5) << "the obstruction is the ramp's top";
        }
    // The check without the list stops at the first hazard: the same verdict.
    EXPECT_EQ(checkSite(ramp, f, x, y, o).ok, false);
}

TEST(NearestMiss, TheTestsAreNamedForTheReport) {
    EXPECT_STREQ(toString(SiteTest::Room), "room");
    EXPECT_STREQ(toString(SiteTest::Margin), "margin");
    EXPECT_STREQ(toString(SiteTest::Confidence), "confidence");
    EXPECT_STREQ(toString(SiteTest::OwnPlane), "own_plane");
    EXPECT_STREQ(toString(SiteTest::View), "view");
}

}  // namespace
}  // namespace landsite
