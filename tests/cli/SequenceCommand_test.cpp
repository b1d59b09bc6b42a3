// landsite analyze --sequence DIR over a descent that landsite capture made with the sim rig: the
// per-frame lines, the landsite.sequence/2 report, and one-line errors for a bad folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"
#include "common/TempFolder.h"

namespace fs = std::filesystem;

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// The thesis's three heights, rendered once for every test here.
class SequenceCommand : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        descent_ = new landsite::test::TempFolder;
        const CommandRun run = landsite("capture --source sim --descent 2.44,2.11,1.42 --sim-size 320x240 -q -o " +
                                        descent_->path().string());
        ASSERT_EQ(run.status, 0) << run.out;
    }
    static void TearDownTestSuite() {
        delete descent_;
        descent_ = nullptr;
    }
    std::string descentDir() const { return descent_->path().string(); }

    static landsite::test::TempFolder* descent_;
    landsite::test::TempFolder folder_;
};
landsite::test::TempFolder* SequenceCommand::descent_ = nullptr;

TEST_F(SequenceCommand, ReportsEveryFrameWithoutAndWithMemory) {
    ASSERT_EQ(descent_->names().size(), 3u);
    const std::string json = (folder_ / "sequence.json").string();
    // The rig's open grass holds no disc of the default 0.5 m radius: a smaller vehicle.
    const CommandRun run =
        landsite("analyze --sequence " + descentDir() + " --grid 15x15 --vehicle-radius 0.25 --json " + json);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("frame 1 "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("frame 3 "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("without memory: a site in"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("with memory (decay 0.90)"), std::string::npos) << run.out;

    std::ifstream in(json);
    const auto report = nlohmann::json::parse(in);
    EXPECT_EQ(report["format"], "landsite.sequence/2");
    EXPECT_DOUBLE_EQ(report["memory"]["decay"].get<double>(), 0.9);
    EXPECT_DOUBLE_EQ(report["vehicle_radius_m"].get<double>(), 0.25);
    ASSERT_EQ(report["frames"].size(), 3u);
    // The frames come in descent order (the camera heights the rig flew, measured from the points),
    // also when frames taken in the same second are named "<seconds>.ppm", "<seconds>-2.ppm".
    const double heights[] = {2.44, 2.11, 1.42};
    for (int k = 0; k < 3; ++k) {
        const auto& frame = report["frames"][k];
        EXPECT_TRUE(fs::exists(descent_->path() / frame["file"].get<std::string>())) << frame["file"];
        ASSERT_TRUE(frame["ground"]["valid"].get<bool>()) << k;
        EXPECT_NEAR(frame["ground"]["camera_height_m"].get<double>(), heights[k], 0.05) << k;
        EXPECT_LT(frame["ground"]["camera_tilt_deg"].get<double>(), 3.0) << k;
        EXPECT_DOUBLE_EQ(frame["offset"][0].get<double>(), 0.0);
        EXPECT_LE(frame["sites_without"].size(), 3u);
        EXPECT_LE(frame["sites_with"].size(), 3u);
        for (const char* list : {"sites_without", "sites_with"})
            for (const auto& site : frame[list]) {
                EXPECT_GE(site["radius_m"].get<double>(), 0.25) << list;
                EXPECT_GT(site["score"].get<double>(), 0.0) << list;
                EXPECT_GE(site["p_safe"].get<double>(), 0.99) << list;
                EXPECT_EQ(site["ground"].size(), 2u);
            }
    }
    // The first frame's memory is that frame alone, seen without its camera (which only the frame
    // itself checks its discs against): the frame's best site is the memory's, or one of the
    // memory's lies within two radii of it, better placed on ground the view's edge cuts.
    const auto& first = report["frames"][0];
    ASSERT_FALSE(first["sites_without"].empty());
    ASSERT_FALSE(first["sites_with"].empty());
    auto apart = [](const nlohmann::json& a, const nlohmann::json& b) {
        return std::hypot(a["ground"][0].get<double>() - b["ground"][0].get<double>(),
                          a["ground"][1].get<double>() - b["ground"][1].get<double>());
    };
    double nearest = 1e9;
    for (const auto& site : first["sites_with"]) nearest = std::min(nearest, apart(site, first["sites_without"][0]));
    EXPECT_LT(nearest, 0.5) << first;
    EXPECT_TRUE(first["jump_with_m"].is_null());
    const auto& summary = report["summary"];
    EXPECT_EQ(summary["frames"], 3);
    for (const char* which : {"without_memory", "with_memory"}) {
        const auto& s = summary[which];
        EXPECT_GE(s["frames_with_site"].get<int>(), 1) << which;
        EXPECT_LE(s["changes"].get<int>(), s["jumps"].get<int>()) << which;
        if (s["jumps"].get<int>() > 0) {
            EXPECT_LE(s["mean_jump_m"].get<double>(), s["max_jump_m"].get<double>()) << which;
        }
    }
}

TEST_F(SequenceCommand, PosesShiftTheFramesAndMustMatchTheirCount) {
    const fs::path poses = folder_ / "poses.txt";
    std::ofstream(poses) << "# u v\n0 0\n0.0, 0.0\n\n0 0  # the last frame\n";
    CommandRun run = landsite("analyze --sequence " + descentDir() + " --grid 15x15 --poses " + poses.string() +
                              " --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);  // nothing else on stdout
    EXPECT_EQ(report["poses"], poses.string());
    EXPECT_EQ(report["frames"].size(), 3u);

    std::ofstream(poses) << "0 0\n0.5 0\n";
    run = landsite("analyze --sequence " + descentDir() + " --grid 15x15 --poses " + poses.string());
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("2 poses for 3 data sets"), std::string::npos) << run.out;
    EXPECT_EQ(lineCount(run.out), 1) << run.out;
}

TEST_F(SequenceCommand, BadFoldersAndFlagsGiveOneLineAndExitOne) {
    const fs::path empty = folder_ / "empty";
    fs::create_directory(empty);
    const fs::path broken = folder_ / "broken";
    fs::create_directory(broken);
    fs::copy_file(descent_->path() / descent_->names()[0], broken / "1.ppm");
    std::ofstream(broken / "2.ppm") << "P6\n#time=1\n#pointcount=1000000000000\n";
    const std::string cases[] = {
        "analyze --sequence " + (folder_ / "missing").string(),
        "analyze --sequence " + empty.string(),
        "analyze --sequence " + broken.string() + " --grid 15x15 -q",
        "analyze --sequence " + descentDir() + " --memory-decay 1",
        "analyze --sequence " + descentDir() + " --memory-threshold 0.5",
        "analyze --sequence " + descentDir() + " --criteria thesis",
        "analyze --sequence " + descentDir() + " --poses " + (folder_ / "none.txt").string(),
        "analyze --sequence " + descentDir() + " --csv -",
        "analyze --sequence " + descentDir() + " " + (descent_->path() / descent_->names()[0]).string(),
        "analyze",
    };
    for (const std::string& args : cases) {
        const CommandRun run = landsite(args);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(lineCount(run.out), 1) << args << "\n" << run.out;
        EXPECT_NE(run.out.find("landsite: error: "), std::string::npos) << args << "\n" << run.out;
    }
    EXPECT_NE(landsite("analyze --sequence " + empty.string()).out.find("no data sets"), std::string::npos);
    EXPECT_NE(landsite("analyze --sequence " + broken.string() + " -q").out.find("2.ppm"), std::string::npos);
    EXPECT_NE(landsite("analyze --sequence " + descentDir() + " --memory-decay 1").out.find("--memory-decay"),
              std::string::npos);
    EXPECT_NE(landsite("analyze --sequence " + descentDir() + " --memory-threshold 0.5").out.find("--confidence"),
              std::string::npos);
}

TEST_F(SequenceCommand, NeverOverwritesTheReport) {
    const std::string json = (folder_ / "s.json").string();
    std::ofstream(json) << "keep";
    CommandRun run = landsite("analyze --sequence " + descentDir() + " --grid 15x15 -q --json " + json);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("exists"), std::string::npos) << run.out;
    std::ifstream in(json);
    std::string kept;
    in >> kept;
    EXPECT_EQ(kept, "keep");
    run = landsite("analyze --sequence " + descentDir() + " --grid 15x15 -q --force --json " + json);
    EXPECT_EQ(run.status, 0) << run.out;
}

}  // namespace
