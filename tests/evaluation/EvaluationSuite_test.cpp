// The suite's cases, the tilted camera's vertical, and the sim rig's truth beside its stereo cloud.
#include "landsite/evaluation/EvaluationSuite.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/core/Error.h"
#include "landsite/evaluation/CellTruth.h"
#include "landsite/evaluation/RigTruth.h"
#include "landsite/stereo/DisparityMatcher.h"

namespace landsite {
namespace {

TEST(EvaluationSuite, CasesPerFamilyAndSeed) {
    SuiteOptions o;
    o.seeds = 2;
    o.families = allSuiteFamilies();
    const std::vector<SuiteCase> cases = makeSuite(o);
    // Per seed: 3 obstacle heights, 1 pallet, 1 holes, 2 sloped, 1 tilted, 1 sim, 3 wide, 1 overhang, 1 road.
    EXPECT_EQ(cases.size(), 2u * 14u);
    std::set<std::string> names;
    for (const SuiteCase& c : cases) names.insert(c.name);
    EXPECT_EQ(names.size(), cases.size());
    int tilted = 0, obstacles = 0;
    for (const SuiteCase& c : cases) {
        tilted += c.camera_tilted;
        obstacles += c.family == SuiteFamily::Obstacles;
        EXPECT_EQ(c.camera_tilted, c.family == SuiteFamily::TiltedCamera) << c.name;
    }
    EXPECT_EQ(tilted, 2);
    EXPECT_EQ(obstacles, 6);
    EXPECT_EQ(cases.front().name, "obstacles h2.44 s1");
    int wide = 0;
    for (const SuiteCase& c : cases) {
        if (c.family == SuiteFamily::WideBaseline) {
            ++wide;
            EXPECT_DOUBLE_EQ(c.spec.baseline_m, 0.30);
            EXPECT_DOUBLE_EQ(c.spec.focal_px, 1000.0);
            EXPECT_DOUBLE_EQ(c.spec.max_depth_m, 20.0);
            EXPECT_DOUBLE_EQ(c.spec.camera_height_m, kWideBaselineHeights[(wide - 1) % 3]);
        }
        if (c.family == SuiteFamily::Overhang) {
            EXPECT_GE(c.spec.camera_pitch_deg, 35.0) << c.name;
        }
        if (c.family == SuiteFamily::Road) {
            EXPECT_GE(c.spec.camera_pitch_deg, 78.0) << c.name;
        }
    }
    EXPECT_EQ(wide, 6);
    for (const char* name : {"wide", "overhang", "road"}) EXPECT_STREQ(toString(parseSuiteFamily(name)), name);
}

TEST(EvaluationSuite, BadOptionsNameTheFlag) {
    SuiteOptions o;
    o.seeds = 0;
    EXPECT_THROW(makeSuite(o), OptionsError);
    o.seeds = 1;
    o.heights = {9.0};
    try {
        makeSuite(o);
        FAIL() << "no error";
    } catch (const OptionsError& e) {
        EXPECT_NE(std::string(e.what()).find("--heights"), std::string::npos);
    }
    EXPECT_THROW(parseSuiteFamily("forest"), OptionsError);
    EXPECT_EQ(parseSuiteFamily("sim"), SuiteFamily::SimRig);
}

TEST(EvaluationSuite, CaseOptionsTakeTheTrueVerticalAndTheMatchersNoise) {
    AnalysisOptions base;
    base.disparity_noise_px = 0.01;
    GroundTruth truth;
    truth.up = Eigen::Vector3d(0, -0.6, -0.8);
    SuiteCase synth_case;
    const AnalysisOptions o = caseAnalysisOptions(base, Criteria::Thesis, truth, synth_case, {});
    EXPECT_EQ(o.criteria, Criteria::Thesis);
    EXPECT_TRUE(o.up.isApprox(truth.up)) << o.up.transpose();
    EXPECT_EQ(o.disparity_noise_px, 0.01) << "synth's scenes have exact disparities: the option stands";
    SuiteCase sim_case;
    sim_case.family = SuiteFamily::SimRig;
    StereoOptions stereo;
    const AnalysisOptions sim = caseAnalysisOptions(base, Criteria::Landsite, truth, sim_case, stereo);
    EXPECT_EQ(sim.disparity_noise_px, disparityNoisePx(stereo.matcher.kind));
    EXPECT_GT(sim.disparity_noise_px, 0.01);
    base.up_auto = true;
    const AnalysisOptions estimated = caseAnalysisOptions(base, Criteria::Landsite, truth, synth_case, stereo);
    EXPECT_TRUE(estimated.up.isApprox(base.up)) << "--up auto: the vertical is the analysis's to find";
}

TEST(EvaluationSuite, TiltedCameraSeesLevelGround) {
    SuiteOptions o;
    o.seeds = 1;
    o.families = {SuiteFamily::TiltedCamera};
    const std::vector<SuiteCase> cases = makeSuite(o);
    ASSERT_EQ(cases.size(), 1u);
    EXPECT_DOUBLE_EQ(cases[0].spec.ground_tilt_deg, 57.0);
    const CaseScene cs = makeCaseScene(cases[0]);
    // The ground is level against the true vertical, which is 57 degrees off the optical axis.
    EXPECT_NEAR(slopeAgainstDeg(cs.truth.ground_normal, cs.truth.up), 0.0, 1e-9);
    EXPECT_NEAR(lineAngleDeg(cs.truth.up, Eigen::Vector3d::UnitZ()), 57.0, 1e-6);
    EXPECT_GT(cs.scene.points.size(), 10000u);
}

TEST(EvaluationSuite, SimRigTruthMatchesTheRigAndItsStereoCloud) {
    SuiteCase c;
    c.family = SuiteFamily::SimRig;
    c.spec.scene = SynthSceneKind::Pallet;
    c.spec.tilt_deg = 15.89;
    c.spec.camera_height_m = 2.44;
    const CaseScene cs = makeCaseScene(c);
    ASSERT_GT(cs.scene.points.size(), 100000u);

    // The truth's objects per pixel are the rig's own map of them.
    SimRigOptions rig;
    rig.heights = {2.44};
    rig.tilt_deg = 15.89;
    SimRigFrameSource source(rig);
    ASSERT_TRUE(source.next().has_value());
    const cv::Mat& ids = source.truth().object_ids;
    std::size_t same = 0, pixels = 0;
    for (int i = 0; i < cs.truth.height(); ++i)
        for (int j = 0; j < cs.truth.width(); ++j, ++pixels) same += ids.at<int>(i, j) == cs.truth.object_ids[cs.truth.index(i, j)];
    EXPECT_EQ(same, pixels);

    // Stereo's depths agree with the truth's on most points: within 3 % for 90 % of them.
    std::vector<double> errors;
    for (const Point& p : cs.scene.points) {
        const float z = cs.truth.depth[cs.truth.index(p.i, p.j)];
        if (z > 0) errors.push_back(std::abs(p.z - z) / z);
    }
    ASSERT_GT(errors.size(), 100000u);
    std::nth_element(errors.begin(), errors.begin() + errors.size() * 9 / 10, errors.end());
    EXPECT_LT(errors[errors.size() * 9 / 10], 0.03);
}

}  // namespace
}  // namespace landsite
