#include "landsite/app/CellSummary.h"

#include <limits>

#include <gtest/gtest.h>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite::app {
namespace {

CellResult flatCell() {
    CellResult c;
    c.corners.fill(Eigen::Vector3d::Zero());  // Eigen leaves them uninitialised
    c.row = 12;
    c.col = 7;
    c.points = 812;
    c.verdict = Verdict::Safe;
    c.has_plane = true;
    c.slope_deg = 3.24;
    c.neighbor_deg = 4.06;
    c.kurtosis = 0.354;
    c.rms_m = 0.004;  // not what the title shows: roughness is
    c.roughness_m = 0.0123;
    return c;
}

TEST(CellSummary, DescribesASafeCellWithEveryFigure) {
    EXPECT_EQ(describeCell(flatCell()),
              "cell (12, 7): slope 3.2\xC2\xB0, neighbour 4.1\xC2\xB0, kurtosis 0.35, roughness 12.3 mm, "
              "812 points, safe");
}

TEST(CellSummary, AnUnsafeCellSaysWhy) {
    CellResult c = flatCell();
    c.slope_deg = 38.0;
    c.verdict = Verdict::Unsafe;
    c.reasons = kTooSteep | kTooRough;
    EXPECT_EQ(describeCell(c),
              "cell (12, 7): slope 38.0\xC2\xB0, neighbour 4.1\xC2\xB0, kurtosis 0.35, roughness 12.3 mm, "
              "812 points, unsafe: too_steep, too_rough");
}

TEST(CellSummary, MissingFiguresReadNotAvailable) {
    CellResult c;
    c.corners.fill(Eigen::Vector3d::Zero());  // Eigen leaves them uninitialised
    c.row = 0;
    c.col = 1;
    c.points = 1;
    c.verdict = Verdict::Unknown;
    c.reasons = kTooFewPoints;
    EXPECT_EQ(describeCell(c),
              "cell (0, 1): slope n/a, neighbour n/a, kurtosis n/a, roughness n/a, 1 point, unknown: too_few_points");
    CellResult lonely = flatCell();
    lonely.neighbor_deg.reset();
    EXPECT_NE(describeCell(lonely).find("neighbour n/a, kurtosis 0.35"), std::string::npos);
}

LandingSite sampleSite() {
    LandingSite s;
    s.rank = 1;
    s.row = 14;
    s.col = 15;
    s.ground = {0.013, -0.162};
    s.clearance_m = 0.344;
    s.clearance_m = 0.344;
    s.obstacle_distance_m = std::numeric_limits<double>::infinity();
    s.distance_m = 0.1625;
    s.slope_deg = 6.27;
    s.roughness_m = 0.0251;
    s.score = 0.1584;
    s.reasons = {"clear_disc", "level"};
    return s;
}

TEST(CellSummary, SiteColumnsGiveThePlaceOnTheGroundItsRoomDistanceAndScore) {
    const SiteColumns c = siteColumns(sampleSite());
    EXPECT_EQ(c.ground, "(+0.01, -0.16) m");
    EXPECT_EQ(c.clear_radius, "0.34 m");
    EXPECT_EQ(c.distance, "0.16 m");
    EXPECT_EQ(c.score, "0.158");
}

TEST(CellSummary, DescribesASiteWithItsReasons) {
    LandingSite s = sampleSite();
    EXPECT_EQ(describeSite(s),
              "site 1: ground (+0.01, -0.16) m, clear radius 0.34 m, 0.16 m away, slope 6.3\xC2\xB0, "
              "roughness 25.1 mm, score 0.158 (clear_disc, level)");
    s.obstacle_distance_m = 0.8;
    s.reasons.clear();
    EXPECT_EQ(describeSite(s),
              "site 1: ground (+0.01, -0.16) m, clear radius 0.34 m, obstruction 0.80 m away, 0.16 m away, "
              "slope 6.3\xC2\xB0, roughness 25.1 mm, score 0.158");
}

TEST(CellSummary, TheTitleNamesTheSceneAndTheLastSelectedCell) {
    ViewState v;
    EXPECT_EQ(windowTitle("", v, nullptr), "landsite");
    EXPECT_EQ(windowTitle("a.ppm", v, nullptr), "landsite \xE2\x80\x94 a.ppm");

    GridAnalysis a;
    a.options.rows = 13;
    a.options.cols = 8;
    a.cells.resize(13 * 8);
    a.cells[12 * 8 + 7] = flatCell();
    EXPECT_EQ(windowTitle("a.ppm", v, &a), "landsite \xE2\x80\x94 a.ppm");  // nothing clicked yet
    v.has_last_selected = true;
    v.last_selected = {12, 7};
    EXPECT_EQ(windowTitle("a.ppm", v, &a), "landsite \xE2\x80\x94 a.ppm \xE2\x80\x94 " + describeCell(flatCell()));
    // A cell the analysis does not have (the grid shrank) adds nothing.
    v.last_selected = {13, 0};
    EXPECT_EQ(windowTitle("a.ppm", v, &a), "landsite \xE2\x80\x94 a.ppm");
}

}  // namespace
}  // namespace landsite::app
