// `landsite evaluate`'s flags (src/cli/EvaluateCommand.cpp): one-line errors, and a JSON file that
// is never overwritten without --force.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"
#include "common/TempFolder.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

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
