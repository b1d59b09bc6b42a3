#include "landsite/report/Report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace landsite {
namespace {

// A 2x2 analysis built by hand, so that the report is tested apart from the analysis itself.
GridAnalysis twoByTwo() {
    GridAnalysis a;
    a.options.rows = 2;
    a.options.cols = 2;
    a.cells.resize(4);
    for (int k = 0; k < 4; ++k) {
        CellResult& c = a.cells[k];
        c.row = k / 2;
        c.col = k % 2;
        c.pixels = {c.col * 10, c.col * 10 + 10, c.row * 8, c.row * 8 + 8};
    }
    CellResult& safe = a.cells[0];
    safe.points = 120;
    safe.verdict = Verdict::Safe;
    safe.has_plane = true;
    safe.normal = {0, 0, 1};
    safe.centroid = {0.25, -0.5, 2.44};
    safe.slope_deg = 1.5;
    safe.slope_sigma_deg = 0.3;
    safe.neighbor_deg = 2.0;
    safe.kurtosis = -0.2;
    safe.rms_m = 0.004;
    safe.max_residual_m = 0.012;
    safe.size_m = {0.1, 0.09};
    CellResult& steep = a.cells[1];
    steep = safe;
    steep.row = 0;
    steep.col = 1;
    steep.pixels = {10, 20, 0, 8};
    steep.verdict = Verdict::Unsafe;
    steep.reasons = kTooSteep | kTooRough;
    steep.slope_deg = 40;
    steep.kurtosis.reset();
    a.cells[2].points = 3;
    a.cells[2].reasons = kTooFewPoints;
    a.cells[3].points = 0;
    a.cells[3].reasons = kTooFewPoints;
    LandingSite site;
    site.rank = 1;
    site.centroid = {0.25, -0.5, 2.44};
    site.ground = {0.25, -0.5};
    site.clearance_m = 0.35;
    site.obstacle_distance_m = std::numeric_limits<double>::infinity();  // none in view
    site.distance_m = std::hypot(0.25, 0.5);
    site.slope_deg = 1.5;
    site.roughness_m = 0.01;
    site.score = 0.8;
    site.reasons = {"clear_disc", "obstacle_free_margin", "level"};
    a.sites.push_back(site);
    a.ground.valid = true;
    a.ground.up = {0, 0, -1};
    a.ground.offset = -2.44;
    a.ground.origin = {0, 0, 2.44};
    a.ground.camera_height_m = 2.44;
    a.ground.inlier_cells = 1;
    a.estimated_ground = a.ground;
    return a;
}

Scene smallScene() {
    Scene s;
    s.timestamp = 1226880000;
    s.image = Image(20, 16);
    s.points.resize(7);
    return s;
}

TEST(Report, HoldsTheFieldsOfTheSchema) {
    const GridAnalysis a = twoByTwo();
    const auto j = makeReport(smallScene(), a, {12.5, 1.25}, "scene.ppm");
    EXPECT_EQ(j["format"], "landsite.report/2");
    // Format 2's additions: the vertical, the elevation map, each site's probability and figures.
    EXPECT_TRUE(j["vertical"].contains("tilt_deg"));
    EXPECT_TRUE(j["vertical"]["warnings"].is_array());
    EXPECT_EQ(j["vertical"]["source"], "given");
    EXPECT_TRUE(j["elevation_map"].contains("resolution_m"));
    EXPECT_DOUBLE_EQ(j["criteria"]["confidence"].get<double>(), 0.99);
    ASSERT_FALSE(j["sites"].empty());
    for (const char* key : {"p_safe", "slope_sigma_deg", "deviation_m", "deviation_sigma_m", "unknown_share"})
        EXPECT_TRUE(j["sites"][0].contains(key)) << key;
    EXPECT_EQ(j["scene"]["points"], 7);
    EXPECT_EQ(j["scene"]["width"], 20);
    EXPECT_EQ(j["scene"]["height"], 16);
    EXPECT_EQ(j["scene"]["timestamp"], 1226880000);
    EXPECT_EQ(j["grid"]["rows"], 2);
    EXPECT_EQ(j["grid"]["cols"], 2);
    EXPECT_DOUBLE_EQ(j["criteria"]["max_slope_deg"].get<double>(), 25.0);
    EXPECT_EQ(j["criteria"]["fit"], toString(a.options.fit));
    EXPECT_DOUBLE_EQ(j["timing_ms"]["load"].get<double>(), 12.5);
    EXPECT_DOUBLE_EQ(j["timing_ms"]["analyze"].get<double>(), 1.25);
    EXPECT_EQ(j["counts"]["safe"], 1);
    EXPECT_EQ(j["counts"]["unsafe"], 1);
    EXPECT_EQ(j["counts"]["unknown"], 2);
    ASSERT_EQ(j["cells"].size(), 4u);
    // Row-major order.
    EXPECT_EQ(j["cells"][1]["row"], 0);
    EXPECT_EQ(j["cells"][1]["col"], 1);
    EXPECT_EQ(j["cells"][0]["verdict"], "safe");
    EXPECT_DOUBLE_EQ(j["cells"][0]["centroid"][2].get<double>(), 2.44);
    EXPECT_DOUBLE_EQ(j["cells"][0]["kurtosis"].get<double>(), -0.2);
    EXPECT_EQ(j["cells"][1]["verdict"], "unsafe");
    EXPECT_EQ(j["cells"][1]["reasons"], nlohmann::json::array({"too_steep", "too_rough"}));
    EXPECT_TRUE(j["cells"][1]["kurtosis"].is_null());
    // A cell without a plane reports nulls, not zeros that would read as a flat plane.
    EXPECT_EQ(j["cells"][2]["verdict"], "unknown");
    EXPECT_TRUE(j["cells"][2]["slope_deg"].is_null());
    EXPECT_TRUE(j["cells"][2]["normal"].is_null());
    ASSERT_EQ(j["sites"].size(), 1u);
    EXPECT_EQ(j["sites"][0]["rank"], 1);
    EXPECT_DOUBLE_EQ(j["sites"][0]["clearance_m"].get<double>(), 0.35);
    EXPECT_DOUBLE_EQ(j["sites"][0]["radius_m"].get<double>(), 0.35);
    EXPECT_DOUBLE_EQ(j["sites"][0]["ground"][1].get<double>(), -0.5);
    EXPECT_TRUE(j["sites"][0]["obstacle_distance_m"].is_null());  // infinity: no obstruction in view
    EXPECT_EQ(j["sites"][0]["reasons"], nlohmann::json::array({"clear_disc", "obstacle_free_margin", "level"}));
    EXPECT_DOUBLE_EQ(j["criteria"]["vehicle_radius_m"].get<double>(), 0.5);
    EXPECT_EQ(j["criteria"]["name"], "landsite");
    EXPECT_TRUE(j["criteria"]["max_kurtosis"].is_null());  // off
    EXPECT_EQ(j["ground"]["valid"], true);
    EXPECT_DOUBLE_EQ(j["ground"]["camera_height_m"].get<double>(), 2.44);
    EXPECT_DOUBLE_EQ(j["ground"]["estimated"]["slope_deg"].get<double>(), 0.0);
    EXPECT_EQ(j["cells"][0]["obstruction"], false);
}

TEST(Report, NonFiniteFiguresBecomeNull) {
    GridAnalysis a = twoByTwo();
    a.cells[0].kurtosis = std::numeric_limits<double>::infinity();
    const auto j = makeReport(smallScene(), a, {}, "x");
    EXPECT_TRUE(j["cells"][0]["kurtosis"].is_null());
    EXPECT_TRUE(nlohmann::json::parse(j.dump()).is_object());
}

// Issue 13, item 10: the report of a 1000x1000 grid took 3.6 GB as one JSON tree. Streamed, it
// must still be the same text, for a grid with cells and for one without.
TEST(Report, TheStreamedReportIsTheWholeReportByteForByte) {
    const GridAnalysis a = twoByTwo();
    const Scene scene = smallScene();
    const ReportTiming timing{1.5, 2.25};
    std::ostringstream streamed;
    writeReportJson(streamed, scene, a, timing, "scene \xff.ppm");
    EXPECT_EQ(streamed.str(), formatJson(makeReport(scene, a, timing, "scene \xff.ppm")));
    EXPECT_NE(streamed.str().find("\"cells\": [\n    {\n      \"centroid\""), std::string::npos) << streamed.str();

    GridAnalysis empty = a;
    empty.cells.clear();
    std::ostringstream none;
    writeReportJson(none, scene, empty, timing, "s.ppm");
    EXPECT_EQ(none.str(), formatJson(makeReport(scene, empty, timing, "s.ppm")));
    EXPECT_EQ(nlohmann::json::parse(none.str())["cells"].size(), 0u);
}

// The cells are written straight from the analysis, not through a JSON tree: the text must still
// be what the tree dumps, for every kind of figure the library formats its own way (integral
// values, negative zero, tiny and huge magnitudes, NaN and infinity, missing optionals), every
// verdict and every combination of reasons.
TEST(Report, TheCellsWrittenDirectlyAreTheDumpedCellsByteForByte) {
    GridAnalysis a = twoByTwo();
    const double awkward[] = {0.0, -0.0, 1.0, -2.0, 0.1, 1.0 / 3.0, 1e-5, 1.5e-7, 123456789.0, 1e15, 1e16, 2.5e21,
                              -7.25e-300, 4.9e-324, std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    const int n = static_cast<int>(std::size(awkward));
    a.cells.clear();
    for (int k = 0; k < 200; ++k) {
        CellResult c;
        c.row = k / 20;
        c.col = k % 20;
        c.points = k * 37 - 5;
        c.pixels = {k, -k, 1000000 + k, 7};
        c.verdict = static_cast<Verdict>(k % 3);
        c.reasons = static_cast<std::uint32_t>(k * 2654435761u) & 0x3ff;
        c.has_plane = k % 7 != 3;
        auto v = [&](int i) { return awkward[(k + i) % n]; };
        c.normal = {v(0), v(1), v(2)};
        c.centroid = {v(3), v(4), v(5)};
        c.slope_deg = v(6);
        c.slope_sigma_deg = v(7);
        if (k % 5 != 1) c.neighbor_deg = v(8);
        if (k % 4 != 2) c.kurtosis = v(9);
        c.rms_m = v(10);
        c.max_residual_m = v(11);
        c.roughness_m = v(12);
        c.relief_m = v(13);
        c.step_m = v(14);
        c.obstacle_height_m = v(15);
        c.obstruction = k % 2 == 0;
        c.size_m = {v(16), v(0) * 3};
        a.cells.push_back(c);
    }
    const Scene scene = smallScene();
    std::ostringstream streamed;
    writeReportJson(streamed, scene, a, {}, "s.ppm");
    const std::string whole = formatJson(makeReport(scene, a, {}, "s.ppm"));
    ASSERT_EQ(streamed.str().size(), whole.size());
    EXPECT_EQ(streamed.str(), whole);
    EXPECT_NE(whole.find("-0.0"), std::string::npos);
    EXPECT_NE(whole.find("1e-05"), std::string::npos);
    EXPECT_NE(whole.find("\"neighbor_deg\": null"), std::string::npos);
}

TEST(Report, CsvHasAHeaderAndOneLinePerCell) {
    std::ostringstream written;
    writeCellsCsv(written, twoByTwo());
    const std::string csv = written.str();
    std::istringstream in(csv);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0].rfind("row,col,points,verdict,reasons,slope_deg", 0), 0u);
    EXPECT_EQ(lines[2].rfind("0,1,120,unsafe,too_steep;too_rough,40,", 0), 0u);
    // The figures the JSON's cells carry (docs/report.md says the CSV has the same), last.
    EXPECT_NE(lines[0].find(",size_y_m,relief_m,step_m,obstacle_height_m,obstruction"), std::string::npos) << lines[0];
    EXPECT_EQ(lines[1].substr(lines[1].size() - 8), ",0,0,0,0") << lines[1];
    // Same number of fields on every line, planes or not.
    const auto fields = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
    for (const auto& l : lines) EXPECT_EQ(fields(l), fields(lines[0])) << l;
}

TEST(Report, SummaryNamesCountsAndTopSite) {
    const std::string text = formatSummary(smallScene(), twoByTwo(), {3.0, 0.5}, "scene.ppm");
    EXPECT_NE(text.find("1 safe, 1 unsafe, 2 unknown"), std::string::npos) << text;
    EXPECT_NE(text.find("1. (+0.25, -0.50), 0.56 m away, clear radius 0.35 m, slope 1.5 +- 0.0 deg"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("p_safe 1.0000"), std::string::npos) << text;
    EXPECT_NE(text.find("ground: camera 2.44 m above it, tilted 0.0 deg"), std::string::npos) << text;
    EXPECT_NE(text.find("2008-11-17"), std::string::npos) << text;
}

TEST(Report, SummarySaysWhenThereIsNoSite) {
    GridAnalysis a = twoByTwo();
    a.sites.clear();
    const std::string text = formatSummary(smallScene(), a, {}, "scene.ppm");
    EXPECT_NE(text.find("no landing site"), std::string::npos) << text;
}

// The ground's line names the camera's height, its tilt and the ground's support; under --up auto
// where the vertical came from; without a plane, that there is none.
TEST(Report, TheGroundsLineGivesItsTiltAndSupport) {
    GridAnalysis a = twoByTwo();
    a.ground.camera_tilt_deg = 12.34;
    a.ground_support = 0.916;
    a.elevation.points_used = 100;
    EXPECT_EQ(describeGround(a), "camera 2.44 m above it, tilted 12.3 deg, 92 % of the points on it");
    a.options.up_auto = true;
    EXPECT_NE(describeGround(a).find("(vertical from the ground plane)"), std::string::npos);
    EXPECT_NE(formatSummary(smallScene(), a, {}, "scene.ppm").find("92 % of the points on it"), std::string::npos);
    a.elevation.points_used = 0;  // no map (the thesis's criteria): no support to give
    EXPECT_EQ(describeGround(a).find("%"), std::string::npos);
    a.ground.valid = false;
    EXPECT_EQ(describeGround(a), "no plane found (too few cells with planes agree)");
}

TEST(Report, NoSiteSaysWhyForEitherCriteria) {
    GridAnalysis a = twoByTwo();
    a.sites.clear();
    a.options.criteria = Criteria::Thesis;
    EXPECT_EQ(explainNoSite(a), "no safe cell");
    a.options.criteria = Criteria::Landsite;
    EXPECT_EQ(explainNoSite(a), "no point falls on the ground map");  // a ground, but no footprints
    a.ground.valid = false;
    EXPECT_NE(explainNoSite(a).find("no ground plane found"), std::string::npos);
}

// With a footprint map and no site, the sentence comes from the nearest miss: the test it fails
// and what stops it; the JSON carries the same under "no_site".
TEST(Report, NoSiteNamesTheTestTheNearestMissFailsAndWhatStopsIt) {
    GridAnalysis a = twoByTwo();
    a.sites.clear();
    a.footprints.width = 2;
    a.footprints.height = 1;
    a.footprints.reasons = {kMapUneven, 0};
    NearestMiss miss;
    miss.failed = SiteTest::Room;
    miss.clearance_m = 0.42;
    miss.blocking = {{0, 0, {0.3, 0}, 0, kMapUneven}, {1, 0, {0.35, 0}, 0, kMapUneven | kMapUnknown},
                     {2, 0, {0.4, 0}, 0, kMapUneven}};
    a.nearest_miss = miss;
    EXPECT_EQ(explainNoSite(a),
              "the widest clear ground is 0.42 m in radius, under the vehicle's 0.50 m (map cells: uneven 50 %); "
              "what stops the roomiest disc: 3 uneven, 1 unknown map cells");
    a.nearest_miss->failed = SiteTest::Margin;
    a.nearest_miss->obstacle_distance_m = 0.61;
    EXPECT_NE(explainNoSite(a).find("obstruction within the margin (the farthest 0.61 m away, needs 0.75 m)"),
              std::string::npos);
    a.nearest_miss->failed = SiteTest::Confidence;
    a.nearest_miss->p_safe = 0.9312;
    EXPECT_NE(explainNoSite(a).find("safe with probability 0.9312"), std::string::npos);
    a.nearest_miss->failed = SiteTest::OwnPlane;
    a.nearest_miss->own_plane_reasons = kMapUnknown | kMapObstruction;
    EXPECT_EQ(explainNoSite(a),
              "the best clear disc fails on its own plane: unknown, obstruction (3 uneven, 1 unknown map cells)");
    a.nearest_miss->failed = SiteTest::View;
    EXPECT_EQ(explainNoSite(a), "the best clear disc reaches past the edge of the view");

    const nlohmann::json report = makeReport(smallScene(), a, {}, "scene.ppm");
    const nlohmann::json& no_site = report.at("no_site");
    EXPECT_EQ(no_site.at("reason"), explainNoSite(a));
    EXPECT_EQ(no_site.at("nearest_miss").at("failed_test"), "view");
    EXPECT_EQ(no_site.at("nearest_miss").at("blocking_cells").at("uneven"), 3);
    EXPECT_EQ(no_site.at("nearest_miss").at("blocking_cells").at("unknown"), 1);
    a.sites.push_back(LandingSite{});
    EXPECT_TRUE(makeReport(smallScene(), a, {}, "scene.ppm").at("no_site").is_null()) << "a site: nothing to explain";
}

}  // namespace
}  // namespace landsite
