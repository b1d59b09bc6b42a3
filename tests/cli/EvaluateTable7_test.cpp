// `landsite evaluate --table7` (src/cli/EvaluateTable7.cpp): the thesis's Table 7, as a table
// beside the thesis's figures and as JSON.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

TEST(EvaluateTable7, TheTableHasTheSixTilts) {
    const CommandRun run = landsite("evaluate --table7 --seeds 1");
    ASSERT_EQ(run.status, 0) << run.out;
    for (const char* truth : {"0.00", "4.10", "13.07", "15.81", "21.29", "26.52"})
        EXPECT_NE(run.out.find(truth), std::string::npos) << truth << "\n" << run.out;
    EXPECT_NE(run.out.find("26.53"), std::string::npos) << "the thesis's estimate beside";
}

TEST(EvaluateTable7, TheJsonGivesEachTiltsReadings) {
    const CommandRun run = landsite("evaluate --table7 --seeds 1 --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["format"], "landsite.table7/1");
    EXPECT_EQ(report["height_m"], 2.44);
    ASSERT_EQ(report["rows"].size(), 6u);
    for (const auto& row : report["rows"]) {
        const double truth = row["truth_deg"];
        EXPECT_EQ(row["synth_selection"]["scenes"], 1) << truth;
        EXPECT_NEAR(row["synth_selection"]["mean_deg"].get<double>(), truth, 1.0) << truth;
        EXPECT_FALSE(row.contains("sim_selection")) << "the sim rig only with --scenes sim";
    }
}

// With the sim family the rig's stereo readings stand beside synth's: the pallet's slope measured
// on its rendered pair, within 2 degrees at every tilt (SGBM's subpixel bias costs up to 1.8 at
// 21.29 degrees; docs/accuracy.md).
TEST(EvaluateTable7, WithTheSimRigTheStereoReadingsStandBeside) {
    const CommandRun run = landsite("evaluate --table7 --seeds 1 --scenes sim --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    ASSERT_EQ(report["rows"].size(), 6u);
    for (const auto& row : report["rows"]) {
        const double truth = row["truth_deg"];
        ASSERT_TRUE(row.contains("sim_selection")) << truth;
        EXPECT_EQ(row["sim_selection"]["scenes"], 1) << truth;
        EXPECT_NEAR(row["sim_selection"]["mean_deg"].get<double>(), truth, 2.0) << truth;
    }
}

}  // namespace
