// `landsite evaluate` as a script runs it: the JSON on stdout, the table, one-line errors, and a
// JSON file that is never overwritten without --force.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"
#include "common/TempFolder.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

TEST(EvaluateCommand, JsonOnStdoutScoresBothCriteria) {
    const CommandRun run = landsite("evaluate --seeds 1 --scenes holes --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["format"], "landsite.evaluation/1");
    ASSERT_EQ(report["scenes"].size(), 1u);
    EXPECT_EQ(report["scenes"][0]["name"], "holes h3.20 s1");
    for (const char* criteria : {"landsite", "thesis"}) {
        const auto& all = report["totals"][criteria]["all"];
        EXPECT_EQ(all["scenes"], 1) << criteria;
        EXPECT_EQ(all["cells"], 900) << criteria;
        // Level grass: nothing is hazardous, most clear cells are found.
        EXPECT_EQ(all["false_safe_cells"], 0) << criteria;
        EXPECT_GT(all["clear_found_rate"].get<double>(), 0.5) << criteria;
    }
    EXPECT_EQ(report["totals"]["landsite"]["all"]["false_safe_sites"], 0);
}

TEST(EvaluateCommand, TableNamesTheCriteriaAndTheFalseSafeSites) {
    const CommandRun run = landsite("evaluate --seeds 1 --scenes sloped");
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("2 scenes, seeds 1-1"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("landsite  sloped"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("thesis    all"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("landsite criteria: "), std::string::npos) << run.out;
}

TEST(EvaluateCommand, Table7HasTheSixTilts) {
    const CommandRun run = landsite("evaluate --table7 --seeds 1");
    ASSERT_EQ(run.status, 0) << run.out;
    for (const char* truth : {"0.00", "4.10", "13.07", "15.81", "21.29", "26.52"})
        EXPECT_NE(run.out.find(truth), std::string::npos) << truth << "\n" << run.out;
    EXPECT_NE(run.out.find("26.53"), std::string::npos) << "the thesis's estimate beside";
}

TEST(EvaluateCommand, Table7JsonGivesEachTiltsReadings) {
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

TEST(EvaluateCommand, BadFlagsFailOnOneLine) {
    for (const char* args : {"--scenes forest", "--seeds 0", "--heights 2.44,x", "--vehicle-radius -1"}) {
        const CommandRun run = landsite(std::string("evaluate ") + args);
        EXPECT_EQ(run.status, 1) << args << ": " << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << args << ": " << run.out;
        EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << args << ": " << run.out;
    }
}

TEST(EvaluateCommand, JsonFileIsNotOverwrittenWithoutForce) {
    landsite::test::TempFolder folder;
    const std::string path = (folder / "scores.json").string();
    { std::ofstream(path) << "keep"; }
    const CommandRun refused = landsite("evaluate --seeds 1 --scenes holes --json " + path);
    EXPECT_EQ(refused.status, 1) << refused.out;
    EXPECT_NE(refused.out.find("--force"), std::string::npos) << refused.out;
    std::ifstream kept(path);
    std::string text;
    kept >> text;
    EXPECT_EQ(text, "keep");
    const CommandRun forced = landsite("evaluate --seeds 1 --scenes holes --json " + path + " --force");
    ASSERT_EQ(forced.status, 0) << forced.out;
    std::ifstream replaced(path);
    EXPECT_EQ(nlohmann::json::parse(replaced)["format"], "landsite.evaluation/1");
}

}  // namespace
