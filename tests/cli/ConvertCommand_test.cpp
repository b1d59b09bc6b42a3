// landsite convert, and PCD / PLY scenes through analyze as a user gives them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"
#include "common/TempFolder.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/PointCloudFile.h"

namespace {

namespace fs = std::filesystem;
using landsite::test::CommandRun;
using landsite::test::landsite;

class ConvertCommand : public ::testing::Test {
protected:
    landsite::test::TempFolder folder_;
    const fs::path& dir_ = folder_.path();
};

nlohmann::json report(const fs::path& scene) {
    const CommandRun run = landsite("analyze " + scene.string() + " --grid 20x20 --json -");
    EXPECT_EQ(run.status, 0) << run.out;
    return nlohmann::json::parse(run.out);
}

// Issue 12: an organised PCD (and PLY) of a synthetic scene gives the same cells and sites as the
// scene in the thesis's format.
TEST_F(ConvertCommand, AnOrganisedCloudGivesTheSameCellsAndSites) {
    const fs::path scene = dir_ / "field.ppm";
    ASSERT_EQ(landsite("synth --scene obstacles --seed 3 --size 320x240 -o " + scene.string()).status, 0);
    for (const char* format : {"pcd", "ply"}) {
        const fs::path cloud = dir_ / (std::string("field.") + format);
        const CommandRun run = landsite("convert " + scene.string() + " " + cloud.string());
        ASSERT_EQ(run.status, 0) << run.out;
        EXPECT_NE(run.out.find(" points, 320x240 image, as "), std::string::npos) << run.out;
        const nlohmann::json a = report(scene), b = report(cloud);
        EXPECT_EQ(a["counts"], b["counts"]) << format;
        EXPECT_EQ(a["sites"], b["sites"]) << format;
        EXPECT_EQ(a["cells"], b["cells"]) << format;
        EXPECT_EQ(b["elevation_map"]["focal_baseline_source"], "data") << "the disparities came back";
    }
    // And back to the thesis's format, point for point.
    ASSERT_EQ(landsite("convert " + (dir_ / "field.pcd").string() + " " + (dir_ / "back.ppm").string()).status, 0);
    // (EXPECT_TRUE: gtest's diff of two 3 MB texts would take gigabytes.)
    EXPECT_TRUE(landsite::formatDataSet(landsite::readDataSet(dir_ / "back.ppm")) ==
                landsite::formatDataSet(landsite::readDataSet(scene)));
}

TEST_F(ConvertCommand, RefusesWhatItCannotDoInOneLine) {
    const std::string scene = std::string(LANDSITE_SOURCE_DIR) + "/data/model-scene.ppm";
    const fs::path taken = dir_ / "taken.pcd";
    std::ofstream(taken) << "mine";
    const std::string cases[] = {
        "convert " + scene + " " + taken.string(),                       // exists
        "convert " + scene + " " + (dir_ / "x.xyz").string(),            // unknown format
        "convert " + scene + " " + scene + " --force",                  // the input
        "convert " + (dir_ / "missing.pcd").string() + " " + (dir_ / "y.ply").string(),
        "convert " + taken.string() + " " + (dir_ / "y.ply").string(),  // not a cloud
    };
    for (const std::string& args : cases) {
        const CommandRun run = landsite(args);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << args << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << args << "\n" << run.out;
    }
    std::ifstream in(taken);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine");
    EXPECT_FALSE(fs::exists(dir_ / "y.ply"));
}

}  // namespace
