#include "landsite/report/SequenceReport.h"

#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

LandingSite siteAt(double u, double v, int rank = 1, double radius = 0.7, double score = 1.0) {
    LandingSite s;
    s.rank = rank;
    s.ground = {u, v};
    s.clearance_m = radius;
    s.score = score;
    return s;
}

SequenceFrame frameWith(std::string file, std::vector<LandingSite> without, std::vector<LandingSite> with,
                        Eigen::Vector2d offset = Eigen::Vector2d::Zero()) {
    SequenceFrame f;
    f.file = std::move(file);
    f.offset = offset;
    f.ground.valid = true;
    f.ground.camera_height_m = 2.44;
    f.ground.camera_tilt_deg = 0.5;
    f.sites_without = std::move(without);
    f.sites_with = std::move(with);
    return f;
}

// Without memory the chosen site wanders: (0, 0), (0.1, 0), (1.0, 0), none, (1.0, 0.2) (the last
// seen from a camera 0.5 m along u). With memory it stays at (0, 0).
std::vector<SequenceFrame> descent() {
    return {frameWith("a.ppm", {siteAt(0, 0), siteAt(1, 1, 2), siteAt(2, 2, 3), siteAt(3, 3, 4)}, {siteAt(0, 0)}),
            frameWith("b.ppm", {siteAt(0.1, 0)}, {siteAt(0, 0)}),
            frameWith("c.ppm", {siteAt(1.0, 0)}, {siteAt(0, 0)}),
            frameWith("d.ppm", {}, {siteAt(0, 0)}),
            frameWith("e.ppm", {siteAt(0.5, 0.2)}, {siteAt(-0.5, 0)}, {0.5, 0})};
}

TEST(SequenceReport, ChosenSitesAreComparedInTheFirstFramesCoordinates) {
    const auto frames = descent();
    EXPECT_EQ(*chosenSite(frames[4], false), Eigen::Vector2d(1.0, 0.2));
    EXPECT_EQ(*chosenSite(frames[4], true), Eigen::Vector2d(0.0, 0.0));
    EXPECT_FALSE(chosenSite(frames[3], false));
    EXPECT_FALSE(siteJump(frames, 0, false));
    EXPECT_NEAR(*siteJump(frames, 1, false), 0.1, 1e-12);
    EXPECT_NEAR(*siteJump(frames, 2, false), 0.9, 1e-12);
    EXPECT_FALSE(siteJump(frames, 3, false));  // no site in d
    EXPECT_NEAR(*siteJump(frames, 4, false), 0.2, 1e-12);  // from c's, d having none
    EXPECT_NEAR(*siteJump(frames, 4, true), 0.0, 1e-12);
}

TEST(SequenceReport, StabilityCountsJumpsOverTheVehicleRadius) {
    const auto frames = descent();
    const SiteStability without = measureStability(frames, false, 0.5);
    EXPECT_EQ(without.frames, 5);
    EXPECT_EQ(without.frames_with_site, 4);
    EXPECT_EQ(without.jumps, 3);
    EXPECT_NEAR(without.mean_jump_m, 0.4, 1e-12);
    EXPECT_NEAR(without.max_jump_m, 0.9, 1e-12);
    EXPECT_EQ(without.changes, 1);
    EXPECT_EQ(measureStability(frames, false, 1.0).changes, 0);
    const SiteStability with = measureStability(frames, true, 0.5);
    EXPECT_EQ(with.frames_with_site, 5);
    EXPECT_EQ(with.jumps, 4);
    EXPECT_DOUBLE_EQ(with.max_jump_m, 0.0);
    EXPECT_EQ(with.changes, 0);
}

TEST(SequenceReport, JsonHoldsEveryFrameTheTopSitesAndTheSummary) {
    const auto frames = descent();
    SequenceSettings settings;
    settings.directory = "descent";
    settings.memory.decay = 0.8;
    const nlohmann::json j = makeSequenceReport(frames, settings);
    EXPECT_EQ(j["format"], "landsite.sequence/2");
    EXPECT_EQ(j["directory"], "descent");
    EXPECT_TRUE(j["poses"].is_null());
    EXPECT_DOUBLE_EQ(j["memory"]["decay"].get<double>(), 0.8);
    EXPECT_DOUBLE_EQ(j["memory"]["agree_sigmas"].get<double>(), kMemoryAgreeSigmas);
    EXPECT_FALSE(j["memory"].contains("threshold"));
    ASSERT_EQ(j["frames"].size(), 5u);
    const auto& first = j["frames"][0];
    EXPECT_EQ(first["file"], "a.ppm");
    EXPECT_DOUBLE_EQ(first["ground"]["camera_height_m"].get<double>(), 2.44);
    EXPECT_DOUBLE_EQ(first["ground"]["camera_tilt_deg"].get<double>(), 0.5);
    ASSERT_EQ(first["sites_without"].size(), 3u);  // the top three of four
    EXPECT_EQ(first["sites_without"][2]["rank"], 3);
    EXPECT_DOUBLE_EQ(first["sites_without"][1]["ground"][0].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(first["sites_without"][0]["radius_m"].get<double>(), 0.7);
    EXPECT_DOUBLE_EQ(first["sites_without"][0]["score"].get<double>(), 1.0);
    EXPECT_TRUE(first["jump_without_m"].is_null());
    EXPECT_TRUE(first["sites_without"][0]["in_view"].get<bool>());
    EXPECT_TRUE(j["frames"][3]["sites_without"].empty());
    // The last frame's sites in the first frame's coordinates.
    EXPECT_DOUBLE_EQ(j["frames"][4]["sites_without"][0]["ground"][0].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["frames"][4]["sites_with"][0]["ground"][0].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(j["frames"][4]["offset"][0].get<double>(), 0.5);
    EXPECT_NEAR(j["frames"][2]["jump_without_m"].get<double>(), 0.9, 1e-12);
    const auto& summary = j["summary"];
    EXPECT_EQ(summary["frames"], 5);
    EXPECT_NEAR(summary["without_memory"]["mean_jump_m"].get<double>(), 0.4, 1e-12);
    EXPECT_NEAR(summary["without_memory"]["max_jump_m"].get<double>(), 0.9, 1e-12);
    EXPECT_EQ(summary["without_memory"]["changes"], 1);
    EXPECT_EQ(summary["without_memory"]["frames_with_site"], 4);
    EXPECT_EQ(summary["with_memory"]["changes"], 0);
    EXPECT_EQ(summary["with_memory"]["jumps"], 4);
}

TEST(SequenceReport, AnInvalidGroundAndNoJumpsAreNull) {
    std::vector<SequenceFrame> frames{frameWith("a.ppm", {}, {})};
    frames[0].ground.valid = false;
    const nlohmann::json j = makeSequenceReport(frames, {});
    EXPECT_TRUE(j["frames"][0]["ground"]["camera_height_m"].is_null());
    EXPECT_TRUE(j["summary"]["without_memory"]["mean_jump_m"].is_null());
    EXPECT_EQ(j["summary"]["without_memory"]["frames_with_site"], 0);
    EXPECT_NE(formatSequenceFrame(frames, 0).find("no ground plane"), std::string::npos);
    EXPECT_NE(formatSequenceFrame(frames, 0).find("without memory no site"), std::string::npos);
}

TEST(SequenceReport, TextNamesEachFramesChosenSiteAndTheJumps) {
    const auto frames = descent();
    const std::string line = formatSequenceFrame(frames, 2);
    EXPECT_EQ(line,
              "frame 3 c.ppm: camera 2.44 m up, tilt 0.5 deg; without memory (+1.00, +0.00) r 0.70, jump 0.90; "
              "with memory (+0.00, +0.00) r 0.70, jump 0.00\n");
    std::vector<SequenceFrame> gone = frames;
    gone[2].sites_with[0].row = gone[2].sites_with[0].col = -1;
    EXPECT_NE(formatSequenceFrame(gone, 2).find("with memory (+0.00, +0.00) r 0.70 out of view, jump 0.00"),
              std::string::npos);
    EXPECT_FALSE(makeSequenceReport(gone, {})["frames"][2]["sites_with"][0]["in_view"].get<bool>());
    SequenceSettings settings;
    const std::string summary = formatSequenceSummary(frames, settings);
    EXPECT_NE(summary.find("without memory: a site in 4 of 5 frames, jump mean 0.400 m, max 0.900 m, 1 change of place"),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("with memory (decay 0.90): a site in 5 of 5 frames"), std::string::npos)
        << summary;
}

}  // namespace
}  // namespace landsite
