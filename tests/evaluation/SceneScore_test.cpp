// Whole analyses scored against the truth: a flat scene, where nearly all clear ground is found and
// every site is right, and a site placed by hand on an obstacle, which must count as false safe.
#include "landsite/evaluation/SceneScore.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "EvaluationTestScenes.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/evaluation/EvaluationSuite.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

TEST(SceneScore, FlatGroundIsMostlyFoundAndItsSitesAreClear) {
    const SyntheticScene s = makeScene(test::flatGround());
    const AnalysisOptions options;  // landsite's criteria, 30 x 30
    const GridAnalysis a = analyzeScene(s.scene, options);
    const SceneJudge judge(s.scene, s.truth, TruthLimits::of(options));
    const SceneScore score = judge.score(a);
    EXPECT_EQ(score.cells, 900);
    EXPECT_EQ(score.hazardous_cells, 0);
    EXPECT_EQ(score.false_safe_cells, 0);
    EXPECT_EQ(score.clear_cells, 900);  // every cell sees level ground
    // Textureless patches (10 % of the image) leave cells without points; the rest is safe.
    EXPECT_GT(score.clear_found, 0.75 * score.clear_cells) << score.clear_found << " of " << score.clear_cells;
    EXPECT_TRUE(score.clear_disc_exists);
    ASSERT_FALSE(score.sites.empty());
    EXPECT_EQ(score.falseSafeSites(), 0) << score.sites.front().truth.describe(s.truth);
    EXPECT_TRUE(score.chosenClear());
}

// The two scenes where an earlier ground map let a site's disc reach out of the view: on the
// 0.15 m plateau at the image's edge (the view ends sooner on its top than on the ground), and on
// ground seen 57 degrees off straight down, past the 5 m depth limit. Neither may have a false
// safe site, and each still has sites where the truth has room.
TEST(SceneScore, NoSiteReachesOutOfTheView) {
    SuiteOptions suite;
    suite.seeds = 13;
    suite.families = {SuiteFamily::Obstacles, SuiteFamily::TiltedCamera};
    int checked = 0;
    for (const SuiteCase& c : makeSuite(suite)) {
        if (c.name != "obstacles h3.20 s4" && c.name != "tilted 57deg h2.44 s13") continue;
        const CaseScene scene = makeCaseScene(c);
        AnalysisOptions options;
        options.up = scene.truth.up;  // the true vertical, as an IMU gives it
        const GridAnalysis a = analyzeScene(scene.scene, options);
        const SceneScore score = SceneJudge(scene.scene, scene.truth, TruthLimits::of(options)).score(a);
        EXPECT_EQ(score.falseSafeSites(), 0) << c.name;
        for (const auto& site : score.sites)
            EXPECT_FALSE(site.falseSafe()) << c.name << ": " << site.truth.describe(scene.truth);
        ++checked;
    }
    EXPECT_EQ(checked, 2);
}

// Issue 9: the fixed limits of image cells went blind at altitude, where depth noise grows with z^2;
// the elevation map averages it down. Level grass from 4.0 and 4.5 m has truly clear sites.
TEST(SceneScore, SitesAtAltitudeAreFoundAndTrulyClear) {
    for (const double height : {4.0, 4.5}) {
        SynthSpec spec = test::flatGround(2);
        spec.camera_height_m = height;
        const SyntheticScene s = makeScene(spec);
        AnalysisOptions options;
        options.up = s.truth.up;
        const GridAnalysis a = analyzeScene(s.scene, options);
        const SceneScore score = SceneJudge(s.scene, s.truth, TruthLimits::of(options)).score(a);
        ASSERT_TRUE(score.clear_disc_exists) << height;
        ASSERT_FALSE(score.sites.empty()) << height;
        EXPECT_EQ(score.falseSafeSites(), 0) << height;
        EXPECT_TRUE(score.chosenClear()) << height;
        EXPECT_GE(a.sites.front().p_safe, options.confidence);
        // The noise model at this height: 4.1 cm a point at 4 m (f B from the points' disparities).
        EXPECT_TRUE(a.elevation.noise.from_data);
        EXPECT_NEAR(a.elevation.noise.sigmaAt(4.0), 16 * 0.15 / (493 * 0.12), 1e-3);
    }
}

// The obstacle fields' 0.15 m plateau from 3.2 and 4.0 m, mapped at 3 cm for a 0.3 m vehicle:
// stereo smooths its edge over two or three cells, each within max_step of the next, and the flood
// from the ground used to climb it through cells whose heights spread over both levels, or through
// the step's shadow, a band of cells seen by 0 to 5 points against 8 to 17 beside it. A site stood
// on the plateau in each of these scenes; the plateau is off the ground.
TEST(SceneScore, ASmallVehicleFindsNoSiteOnAPlateauWhoseEdgeStereoSmoothed) {
    SuiteOptions suite;
    suite.seeds = 7;
    suite.heights = {3.2, 4.0};
    suite.families = {SuiteFamily::Obstacles};
    const std::vector<std::pair<std::string, Eigen::Vector2d>> sites_before = {
        {"obstacles h3.20 s1", {1.44, -0.75}}, {"obstacles h3.20 s5", {1.44, -0.75}},
        {"obstacles h3.20 s7", {1.44, -0.75}}, {"obstacles h4.00 s1", {1.50, -0.84}},
        {"obstacles h4.00 s7", {1.50, -0.81}}};
    int checked = 0;
    for (const SuiteCase& c : makeSuite(suite)) {
        const auto before = std::find_if(sites_before.begin(), sites_before.end(), [&](const auto& s) { return s.first == c.name; });
        if (before == sites_before.end()) continue;
        const CaseScene scene = makeCaseScene(c);
        AnalysisOptions base;
        base.vehicle_radius_m = 0.3;
        const AnalysisOptions options = caseAnalysisOptions(base, Criteria::Landsite, scene.truth, c, {});
        const GridAnalysis a = analyzeScene(scene.scene, options);
        const SceneScore score = SceneJudge(scene.scene, scene.truth, TruthLimits::of(options)).score(a);
        EXPECT_EQ(score.falseSafeSites(), 0) << c.name;
        for (const auto& site : score.sites)
            EXPECT_FALSE(site.falseSafe()) << c.name << ": " << site.truth.describe(scene.truth);
        // Where the site stood: the plateau's top, 0.15 m up, is known and off the ground.
        const std::ptrdiff_t top = a.elevation.indexAt(before->second);
        ASSERT_GE(top, 0) << c.name;
        EXPECT_NEAR(a.elevation.mean_m[top], 0.15, 0.03) << c.name;
        EXPECT_TRUE(a.footprints.reasons[top] & kMapOffGround) << c.name;
        ++checked;
    }
    EXPECT_EQ(checked, 5);
}

// One point line with x = 1e6, a valid line of the data set, used to stretch the map until every
// site was gone. The map's extent comes from percentiles: no site moves.
TEST(SceneScore, OneWildPointChangesNoSite) {
    SynthSpec spec = test::flatGround(3);
    spec.camera_height_m = 3.2;
    SyntheticScene s = makeScene(spec);
    AnalysisOptions options;
    options.up = s.truth.up;
    const GridAnalysis before = analyzeScene(s.scene, options);
    ASSERT_FALSE(before.sites.empty());
    Point wild = s.scene.points[s.scene.points.size() / 2];
    wild.x = 1e6f;
    s.scene.points.push_back(wild);
    const GridAnalysis after = analyzeScene(s.scene, options);
    ASSERT_EQ(after.sites.size(), before.sites.size());
    for (std::size_t k = 0; k < before.sites.size(); ++k)
        EXPECT_LT((after.sites[k].ground - before.sites[k].ground).norm(), 1e-6) << k;
    EXPECT_EQ(after.elevation.width, before.elevation.width);
    EXPECT_EQ(after.elevation.height, before.elevation.height);
}

TEST(SceneScore, SiteOnAnObstacleIsFalseSafe) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SyntheticScene s = makeScene(spec);
    const AnalysisOptions options;
    GridAnalysis a = analyzeScene(s.scene, options);
    ASSERT_TRUE(a.ground.valid);
    const SceneJudge judge(s.scene, s.truth, TruthLimits::of(options));

    // A site put by hand on box 2's top (0.45 m high).
    const SceneObject* box = nullptr;
    for (const SceneObject& o : s.truth.objects)
        if (o.name == "box 2") box = &o;
    ASSERT_NE(box, nullptr);
    LandingSite on_box;
    on_box.rank = 1;
    on_box.ground = a.ground.toGround(box->centre);
    a.sites = {on_box};
    const SceneScore score = judge.score(a);
    ASSERT_EQ(score.sites.size(), 1u);
    EXPECT_TRUE(score.sites[0].falseSafe());
    EXPECT_EQ(score.falseSafeSites(), 1);
    EXPECT_FALSE(score.chosenClear());
    const std::string why = score.sites[0].truth.describe(s.truth);
    EXPECT_NE(why.find("box 2"), std::string::npos) << why;

    ScoreTotals totals;
    totals.add(score);
    EXPECT_EQ(totals.sites, 1);
    EXPECT_EQ(totals.false_safe_sites, 1);
    EXPECT_EQ(totals.scenes_with_false_safe_site, 1);
    EXPECT_DOUBLE_EQ(totals.falseSafeSiteRate(), 1.0);
    EXPECT_DOUBLE_EQ(totals.chosenClearRate(), 0.0);
}

TEST(SceneScore, TotalsCountScenesWithoutSites) {
    SceneScore none;  // no site although a clear disc was in view
    none.clear_disc_exists = true;
    none.safe_cells = 10;
    none.false_safe_cells = 1;
    none.clear_cells = 20;
    none.clear_found = 5;
    SceneScore one;  // one right site
    one.sites.resize(1);
    one.sites[0].truth.in_view = one.sites[0].truth.on_ground = true;
    one.sites[0].truth.level = one.sites[0].truth.flat = true;
    one.sites[0].truth.margin_clear = true;
    one.clear_disc_exists = true;
    one.safe_cells = 30;
    one.clear_cells = 20;
    one.clear_found = 15;
    ScoreTotals t;
    t.add(none);
    t.add(one);
    EXPECT_EQ(t.scenes, 2);
    EXPECT_EQ(t.scenes_without_site, 1);
    EXPECT_EQ(t.without_site_but_clear_disc, 1);
    EXPECT_EQ(t.scenes_with_site, 1);
    EXPECT_EQ(t.chosen_clear, 1);
    EXPECT_DOUBLE_EQ(t.falseSafeCellRate(), 1.0 / 40);
    EXPECT_DOUBLE_EQ(t.clearFoundRate(), 0.5);
    EXPECT_DOUBLE_EQ(t.falseSafeSiteRate(), 0.0);
    // The right site had p_safe 1: the top bin, truly clear.
    EXPECT_EQ(t.p_safe_sites[3], 1);
    EXPECT_EQ(t.p_safe_clear[3], 1);
}

// Sites fall in p_safe's bins by their probability, and each bin counts its truly clear ones.
TEST(SceneScore, TotalsBinSitesByPSafe) {
    EXPECT_EQ(pSafeBin(0.5), 0);
    EXPECT_EQ(pSafeBin(0.99), 1);
    EXPECT_EQ(pSafeBin(0.9989), 1);
    EXPECT_EQ(pSafeBin(0.999), 2);
    EXPECT_EQ(pSafeBin(0.9999), 3);
    EXPECT_EQ(pSafeBin(1.0), 3);
    SceneScore s;
    s.sites.resize(3);
    s.sites[0].p_safe = 0.995;  // truly clear
    s.sites[0].truth.in_view = s.sites[0].truth.on_ground = s.sites[0].truth.level = true;
    s.sites[0].truth.flat = s.sites[0].truth.margin_clear = true;
    s.sites[1].p_safe = 0.9955;  // false safe
    s.sites[2].p_safe = 0.99999;  // false safe
    ScoreTotals t;
    t.add(s);
    EXPECT_EQ(t.p_safe_sites[1], 2);
    EXPECT_EQ(t.p_safe_clear[1], 1);
    EXPECT_EQ(t.p_safe_sites[2], 0);
    EXPECT_EQ(t.p_safe_sites[3], 1);
    EXPECT_EQ(t.p_safe_clear[3], 0);
}

// A suite family's first seeds, each analysed under its true vertical and judged against its truth.
struct JudgedCase {
    std::string name;
    CaseScene scene;
    AnalysisOptions options;
    GridAnalysis analysis;
    SceneScore score;
};
std::vector<JudgedCase> judgedCases(SuiteFamily family, int seeds) {
    SuiteOptions o;
    o.seeds = seeds;
    o.families = {family};
    std::vector<JudgedCase> out;
    for (const SuiteCase& c : makeSuite(o)) {
        JudgedCase j{c.name, makeCaseScene(c), AnalysisOptions{}, {}, {}};
        j.options.up = j.scene.truth.up;
        j.analysis = analyzeScene(j.scene.scene, j.options);
        j.score = SceneJudge(j.scene.scene, j.scene.truth, TruthLimits::of(j.options)).score(j.analysis);
        out.push_back(std::move(j));
    }
    return out;
}

// A table and a footbridge seen obliquely, the ground under them in view: no site's disc reaches
// under either top (a vehicle coming down there meets it), yet the open grass beside them is found.
TEST(SceneScore, NoSiteUnderTheOverhangSeenObliquely) {
    int found = 0;
    for (const JudgedCase& j : judgedCases(SuiteFamily::Overhang, 3)) {
        EXPECT_EQ(j.score.falseSafeSites(), 0) << j.name;
        found += !j.analysis.sites.empty();
        const Eigen::Vector3d up = j.scene.truth.up;
        for (const SceneObject& top : j.scene.truth.objects) {
            if (top.name != "table top" && top.name != "bridge deck") continue;
            for (const LandingSite& site : j.analysis.sites) {
                const Eigen::Vector3d rel = site.centroid - top.centre;
                const Eigen::Vector3d flat = rel - up.dot(rel) * up;
                const double reach = j.options.vehicle_radius_m;
                const bool under = std::abs(flat.dot(top.axes.col(0))) < 0.5 * top.size.x() + reach &&
                                   std::abs(flat.dot(top.axes.col(1))) < 0.5 * top.size.y() + reach;
                EXPECT_FALSE(under) << j.name << ": site " << site.rank << " under the " << top.name;
            }
        }
    }
    EXPECT_EQ(found, 3);
}

// A forward-looking camera over a road: sites on the near lane, none on a kerb, a pavement or a car.
TEST(SceneScore, AForwardCameraFindsTheRoadAndNothingElse) {
    for (const JudgedCase& j : judgedCases(SuiteFamily::Road, 3)) {
        ASSERT_FALSE(j.analysis.sites.empty()) << j.name;
        EXPECT_EQ(j.score.falseSafeSites(), 0) << j.name;
        EXPECT_TRUE(j.score.chosenClear()) << j.name;
        // The road lies between the kerbs, 3.5 m either side of the camera.
        for (const LandingSite& site : j.analysis.sites) EXPECT_LT(std::abs(site.centroid.x()), 3.5) << j.name;
    }
}

}  // namespace
}  // namespace landsite
