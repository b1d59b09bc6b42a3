// The landsite executable as a script or a supervisor runs it: exit codes, one-line errors, the
// report on stdout, and outputs that are never overwritten silently.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/TempFolder.h"
#include "landsite/io/DataSet.h"

namespace fs = std::filesystem;

namespace {

struct CommandRun {
    int status = -1;
    std::string out;  // stdout and stderr together
};

CommandRun landsite(const std::string& args) {
    const std::string command = std::string(LANDSITE_BINARY_DIR) + "/landsite " + args + " 2>&1";
    CommandRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

const std::string kScene = std::string(LANDSITE_SOURCE_DIR) + "/data/model-scene.ppm";

class AnalyzeCommand : public ::testing::Test {
protected:
    landsite::test::TempFolder folder_;
    const fs::path& dir_ = folder_.path();
};

TEST_F(AnalyzeCommand, SummaryOfTheBundledScene) {
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15");
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("51716 points, 320x240 image"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("grid 15x15, disparity fit"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("top landing sites"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("  1. cell ("), std::string::npos) << run.out;
}

TEST_F(AnalyzeCommand, JsonOnStdoutIsTheWholeReport) {
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15 --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["format"], "landsite.report/1");
    EXPECT_EQ(report["scene"]["points"], 51716);
    EXPECT_EQ(report["grid"]["rows"], 15);
    ASSERT_EQ(report["cells"].size(), 225u);
    int safe = 0;
    for (const auto& cell : report["cells"]) {
        if (cell["verdict"] == "safe") {
            ++safe;
            EXPECT_LE(cell["slope_deg"].get<double>(), 25.0);
            EXPECT_LE(cell["roughness_m"].get<double>(), 0.05);
            EXPECT_TRUE(cell["reasons"].empty());
        }
    }
    EXPECT_EQ(report["counts"]["safe"], safe);
    ASSERT_FALSE(report["sites"].empty());
    // The best site lies on the ground, 2.44 m below the camera, and is a safe cell.
    const auto& best = report["sites"][0];
    EXPECT_NEAR(best["centroid"][2].get<double>(), 2.44, 0.03);
    const int k = best["row"].get<int>() * 15 + best["col"].get<int>();
    EXPECT_EQ(report["cells"][k]["verdict"], "safe");
}

TEST_F(AnalyzeCommand, WritesOutputsOnceAndRefusesToOverwrite) {
    const std::string json = (dir_ / "r.json").string(), png = (dir_ / "o.png").string(),
                      csv = (dir_ / "c.csv").string(), ppm = (dir_ / "o.ppm").string();
    const std::string outputs = " --json " + json + " --overlay " + png + " --csv " + csv + " --overlay-ppm " + ppm;
    CommandRun run = landsite("analyze " + kScene + " -q" + outputs);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_TRUE(run.out.empty()) << run.out;
    for (const auto& f : {json, png, csv, ppm}) EXPECT_GT(fs::file_size(f), 100u) << f;
    const auto before = fs::last_write_time(json);
    run = landsite("analyze " + kScene + " -q --json " + json);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("exists"), std::string::npos) << run.out;
    EXPECT_EQ(fs::last_write_time(json), before);
    run = landsite("analyze " + kScene + " -q --force --json " + json);
    EXPECT_EQ(run.status, 0) << run.out;
}

TEST_F(AnalyzeCommand, WhatItWritesReadsBack) {
    // The thesis's own reader could not read its writer's files; ours reads the overlay's scene
    // and the data sets the synth command writes.
    const std::string scene = (dir_ / "s.ppm").string();
    CommandRun run = landsite("synth --scene pallet --tilt 13.07 --size 320x240 -o " + scene);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NO_THROW((void)landsite::readDataSet(scene));
    run = landsite("analyze " + scene + " --grid 15x15 -q");
    EXPECT_EQ(run.status, 0) << run.out;
}

TEST_F(AnalyzeCommand, BadInputGivesOneLineAndExitOne) {
    std::ofstream(dir_ / "bad.ppm") << "P6\n#time=1\n#pointcount=1000000000000\n";
    const std::string cases[] = {
        "analyze " + (dir_ / "missing.ppm").string(),
        "analyze " + (dir_ / "bad.ppm").string(),
        "analyze " + dir_.string(),
        "analyze " + kScene + " --grid 0x30",
        "analyze " + kScene + " --grid banana",
        "analyze " + kScene + " --fit magic",
        "analyze " + kScene + " --up 0,0,0",
        "analyze " + kScene + " --max-slope -3",
    };
    for (const auto& args : cases) {
        const CommandRun run = landsite(args);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << args << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << args << "\n" << run.out;
    }
}

}  // namespace
