// `landsite evaluate`'s suite (src/cli/EvaluateSuite.cpp) as a script runs it: the JSON on stdout,
// both criteria scored, and the table naming them.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

TEST(EvaluateSuite, JsonOnStdoutScoresBothCriteria) {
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

TEST(EvaluateSuite, TableNamesTheCriteriaAndTheFalseSafeSites) {
    const CommandRun run = landsite("evaluate --seeds 1 --scenes sloped");
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("2 scenes, seeds 1-1"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("landsite  sloped"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("thesis    all"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("landsite criteria: "), std::string::npos) << run.out;
}

}  // namespace
