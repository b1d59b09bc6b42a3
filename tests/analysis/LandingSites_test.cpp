#include "landsite/analysis/LandingSites.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

// A w x h ground map, all Safe and level, pixel side `res` metres, centred on the point below the
// camera, every pixel in cell 0 of a one-column grid.
GroundMap openGround(int w, int h, double res) {
    GroundMap map;
    map.resolution_m = res;
    map.resize(w, h);
    map.grid_cols = 1;
    map.origin = -0.5 * res * Eigen::Vector2d(w - 1, h - 1);
    for (std::size_t k = 0; k < map.size(); ++k) {
        map.state[k] = GroundState::Safe;
        map.cell[k] = 0;
        map.roughness_m[k] = 0.005f;
    }
    return map;
}

void block(GroundMap& map, int x0, int x1, int y0, int y1, GroundState state, bool obstruction = false) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            map.state[map.index(x, y)] = state;
            map.obstruction[map.index(x, y)] = obstruction;
        }
}

AnalysisOptions vehicle(double radius, double margin) {
    AnalysisOptions o;
    o.vehicle_radius_m = radius;
    o.margin_m = margin;
    o.max_sites = 100;
    return o;
}

// Every site: its disc of the vehicle's radius holds only Safe pixels, no obstruction pixel lies
// within radius + margin, the ranking is by score and the sites are two radii apart.
void expectWellFormed(const std::vector<LandingSite>& sites, const GroundMap& map, const AnalysisOptions& o) {
    for (std::size_t k = 0; k < sites.size(); ++k) {
        const LandingSite& s = sites[k];
        EXPECT_EQ(s.rank, static_cast<int>(k) + 1);
        if (k > 0) {
            EXPECT_LE(s.score, sites[k - 1].score);
        }
        EXPECT_GE(s.clearance_m, o.vehicle_radius_m - 1e-6);
        EXPECT_DOUBLE_EQ(s.radius_m(), s.clearance_m);
        EXPECT_NEAR(s.distance_m, s.ground.norm(), 1e-12);
        for (int y = 0; y < map.height; ++y)
            for (int x = 0; x < map.width; ++x) {
                const double d = (map.centre(x, y) - s.ground).norm();
                const std::size_t i = map.index(x, y);
                if (d + 0.5 * map.resolution_m <= o.vehicle_radius_m) {
                    ASSERT_EQ(map.state[i], GroundState::Safe) << "site " << k << " covers pixel " << x << "," << y;
                }
                if (d + 0.5 * map.resolution_m <= o.vehicle_radius_m + o.margin_m) {
                    ASSERT_FALSE(map.obstruction[i]) << "site " << k << " has an obstruction at " << x << "," << y;
                }
            }
        for (std::size_t m = 0; m < k; ++m)
            EXPECT_GE((sites[m].ground - s.ground).norm(), 2 * o.vehicle_radius_m - 1e-9);
    }
}

TEST(GroundClearance, OpenGroundIsLimitedByTheEdgeInMetres) {
    GroundMap map = openGround(41, 21, 0.05);
    computeClearances(map);
    // The middle pixel is 10 pixels from the top and bottom rows: 10.5 to the ring beyond, less half.
    EXPECT_NEAR(map.clearance_m[map.index(20, 10)], 10.5 * 0.05, 1e-6);
    EXPECT_NEAR(map.clearance_m[map.index(0, 10)], 0.5 * 0.05, 1e-6);
    EXPECT_TRUE(std::isinf(map.obstacle_distance_m[map.index(20, 10)]));
    map.obstruction[map.index(30, 10)] = 1;
    computeClearances(map);
    EXPECT_NEAR(map.obstacle_distance_m[map.index(20, 10)], 9.5 * 0.05, 1e-6);
    // An obstruction on Safe ground does not change the clearance: it is the margin's concern.
    EXPECT_NEAR(map.clearance_m[map.index(20, 10)], 10.5 * 0.05, 1e-6);
}

TEST(LandingSites, OpenGroundPicksThePointBelowTheCamera) {
    GroundMap map = openGround(81, 81, 0.05);  // 4 m square
    computeClearances(map);
    const AnalysisOptions o = vehicle(0.5, 0.25);
    const auto sites = findLandingSites(map, o);
    ASSERT_FALSE(sites.empty());
    EXPECT_NEAR(sites[0].ground.norm(), 0.0, 1e-9);
    EXPECT_NEAR(sites[0].clearance_m, 40.5 * 0.05, 1e-6);
    // Room counts up to three radii: 1.5 m, at distance 0, slope 0, roughness 0.005.
    EXPECT_NEAR(sites[0].score, siteScore(sites[0].clearance_m, 0.0, 0.005, 0.0, 0.05, o), 1e-6);
    EXPECT_NEAR(sites[0].score, 1.5 / (1 + 0.005 / 0.05), 1e-6);
    const std::vector<std::string> expected{"clear_disc", "obstacle_free_margin", "level", "smooth", "below_vehicle"};
    EXPECT_EQ(sites[0].reasons, expected);
    EXPECT_GT(sites.size(), 4u);
    expectWellFormed(sites, map, o);
}

TEST(LandingSites, AVehicleThatDoesNotFitHasNoSite) {
    // A safe strip 0.8 m wide between unsafe ground: no disc of radius 0.5 fits, one of 0.3 does.
    GroundMap map = openGround(81, 81, 0.05);
    block(map, 0, 81, 0, 32, GroundState::Unsafe);
    block(map, 0, 81, 48, 81, GroundState::Unsafe);  // rows 32..47: 16 pixels, 0.8 m
    computeClearances(map);
    EXPECT_TRUE(findLandingSites(map, vehicle(0.5, 0.25)).empty());
    const AnalysisOptions small = vehicle(0.3, 0.1);
    const auto sites = findLandingSites(map, small);
    ASSERT_FALSE(sites.empty());
    expectWellFormed(sites, map, small);
    // The thesis's criteria have no vehicle: every safe pixel can be a site.
    AnalysisOptions thesis = vehicle(0.5, 0.25);
    thesis.criteria = Criteria::Thesis;
    const auto any = findLandingSites(map, thesis);
    ASSERT_FALSE(any.empty());
    EXPECT_EQ(any[0].reasons.front(), "safe_cell");
}

TEST(LandingSites, UnknownGroundIsNeverInsideASite) {
    GroundMap map = openGround(81, 81, 0.05);
    block(map, 38, 43, 38, 43, GroundState::Unknown);  // a hole in the data below the camera
    computeClearances(map);
    const AnalysisOptions o = vehicle(0.5, 0.25);
    const auto sites = findLandingSites(map, o);
    ASSERT_FALSE(sites.empty());
    expectWellFormed(sites, map, o);
    EXPECT_GE(sites[0].ground.norm(), 0.5 + 2 * 0.05 - 1e-9);
}

TEST(LandingSites, AnObstructionKeepsTheMarginClear) {
    // A strip 6 m x 1.25 m: a disc of 0.5 m fits only about its middle line. A pole, one
    // obstruction pixel (its cell unsafe), stands 0.6 m right of the point below the camera.
    GroundMap map = openGround(121, 25, 0.05);
    block(map, 72, 73, 12, 13, GroundState::Unsafe, true);
    computeClearances(map);
    const AnalysisOptions o = vehicle(0.5, 0.25);
    const auto sites = findLandingSites(map, o);
    ASSERT_FALSE(sites.empty());
    expectWellFormed(sites, map, o);
    for (const LandingSite& s : sites) EXPECT_GE(s.obstacle_distance_m, 0.75 - 1e-6);
    // The nearest place that keeps 0.75 m from the pole's pixel (0.575 to 0.625 m from x = 0.6).
    EXPECT_LE(sites[0].ground.x(), -0.15 + 1e-9);
    EXPECT_GE(sites[0].ground.x(), -0.25);
    // Without the margin the disc only has to keep off the pole's unsafe pixel: it lands within a
    // pixel of the point below the camera (one pixel left has 0.05 m more room), inside 0.75 m.
    const auto no_margin = findLandingSites(map, vehicle(0.5, 0.0));
    ASSERT_FALSE(no_margin.empty());
    EXPECT_LE(no_margin[0].ground.norm(), 0.05 + 1e-9);
    EXPECT_LT(no_margin[0].obstacle_distance_m, 0.75);
}

TEST(LandingSites, KeepsAtMostMaxSites) {
    GroundMap map = openGround(161, 161, 0.05);
    computeClearances(map);
    AnalysisOptions o = vehicle(0.5, 0.25);
    EXPECT_GT(findLandingSites(map, o).size(), 3u);
    o.max_sites = 3;
    EXPECT_EQ(findLandingSites(map, o).size(), 3u);
    o.max_sites = 0;
    EXPECT_TRUE(findLandingSites(map, o).empty());
}

TEST(LandingSites, FlatterAndSmootherRankHigher) {
    // Two open areas either side of an unsafe wall at equal distance; the right one is steeper.
    GroundMap map = openGround(161, 61, 0.05);
    block(map, 79, 82, 0, 61, GroundState::Unsafe);
    for (int y = 0; y < 61; ++y)
        for (int x = 82; x < 161; ++x) map.slope_deg[map.index(x, y)] = 10.0f;
    computeClearances(map);
    const AnalysisOptions o = vehicle(0.5, 0.25);
    auto sites = findLandingSites(map, o);
    ASSERT_GE(sites.size(), 2u);
    EXPECT_LT(sites[0].ground.x(), 0);
    EXPECT_DOUBLE_EQ(sites[0].slope_deg, 0.0);
    const auto right = std::find_if(sites.begin(), sites.end(), [](const LandingSite& s) { return s.ground.x() > 0; });
    ASSERT_NE(right, sites.end());
    EXPECT_DOUBLE_EQ(right->slope_deg, 10.0);
    EXPECT_GT(sites[0].score, right->score);
    // Roughness the same way: the right side now level and smoother wins.
    for (int y = 0; y < 61; ++y)
        for (int x = 82; x < 161; ++x) {
            map.slope_deg[map.index(x, y)] = 0.0f;
            map.roughness_m[map.index(x, y)] = 0.0f;
        }
    sites = findLandingSites(map, o);
    ASSERT_FALSE(sites.empty());
    EXPECT_GT(sites[0].ground.x(), 0);
}

TEST(LandingSites, ScoreFormula) {
    AnalysisOptions o;
    o.max_slope_deg = 20;
    o.max_residual_m = 0.04;
    o.vehicle_radius_m = 0.5;
    EXPECT_DOUBLE_EQ(siteScore(1.0, 0.0, 0.0, 0.0, 0.05, o), 1.0);
    EXPECT_DOUBLE_EQ(siteScore(2.0, 0.0, 0.0, 0.0, 0.05, o), 1.5);  // room counts up to 3 radii
    EXPECT_DOUBLE_EQ(siteScore(1.0, 20.0, 0.04, 2.0, 0.05, o), 1.0 / 8);
    EXPECT_DOUBLE_EQ(siteScore(1.0, 10.0, 0.0, 0.0, 0.05, o), 1.0 / 1.5);
    o.criteria = Criteria::Thesis;  // no vehicle: the map's pixel stands for its radius
    EXPECT_DOUBLE_EQ(siteScore(1.0, 0.0, 0.0, 0.2, 0.05, o), 0.15 / 2);
}

TEST(LandingSites, PlacedOnTheCellsPlane) {
    GroundFrame frame;
    frame.valid = true;
    frame.up = Eigen::Vector3d(0, 0, -1);
    frame.offset = -2.0;
    frame.origin = Eigen::Vector3d(0, 0, 2.0);
    std::vector<CellResult> cells(2);
    cells[1].col = 1;
    cells[1].has_plane = true;
    cells[1].normal = Eigen::Vector3d(0, 0, 1);  // a level top 0.3 m above the ground
    cells[1].centroid = Eigen::Vector3d(0.4, 0.1, 1.7);
    LandingSite on_top, on_ground;
    on_top.ground = Eigen::Vector2d(0.5, 0.2);
    on_top.col = 1;
    on_ground.ground = Eigen::Vector2d(-0.5, 0.0);
    on_ground.col = 0;  // cells[0] has no plane: the ground plane
    std::vector<LandingSite> sites{on_top, on_ground};
    placeSites(sites, cells, 2, frame);
    EXPECT_TRUE(sites[0].centroid.isApprox(Eigen::Vector3d(0.5, 0.2, 1.7), 1e-12));
    EXPECT_TRUE(sites[1].centroid.isApprox(Eigen::Vector3d(-0.5, 0.0, 2.0), 1e-12));
    // The grid's width is given, not guessed from the last cell: as a 1 x 2 grid's second row
    // (row 1, column 0) there is no cell, and the site stays on the ground plane.
    LandingSite below = on_top;
    below.row = 1;
    below.col = 0;
    std::vector<LandingSite> more{below};
    placeSites(more, cells, 2, frame);
    EXPECT_TRUE(more[0].centroid.isApprox(Eigen::Vector3d(0.5, 0.2, 2.0), 1e-12));
}

}  // namespace
}  // namespace landsite
