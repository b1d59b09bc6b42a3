// The landsite executable as a script or a supervisor runs it: exit codes, one-line errors, the
// report on stdout, and outputs that are never overwritten silently.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CommandRun.h"
#include "common/TempFolder.h"
#include "landsite/core/Units.h"
#include "landsite/io/DataSet.h"

namespace fs = std::filesystem;

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

const std::string kScene = std::string(LANDSITE_SOURCE_DIR) + "/data/model-scene.ppm";

class AnalyzeCommand : public ::testing::Test {
protected:
    landsite::test::TempFolder folder_;
    const fs::path& dir_ = folder_.path();
};

// The bundled scene is the thesis's model site: its clear ground holds a small vehicle's disc,
// not the default 0.5 m one.
const std::string kSmallVehicle = " --vehicle-radius 0.25 --margin 0.1";

TEST_F(AnalyzeCommand, SummaryOfTheBundledScene) {
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15" + kSmallVehicle);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("51716 points, 320x240 image"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("grid 15x15, disparity fit"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("ground: camera 2.4"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("top landing sites"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("  1. ("), std::string::npos) << run.out;
}

TEST_F(AnalyzeCommand, TheDefaultVehicleFindsNoRoomOnTheModelAndSaysSo) {
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15");
    ASSERT_EQ(run.status, 0) << run.out;
    // The map has room for the disc, but none that keeps the margin clear: the summary says so.
    EXPECT_NE(run.out.find("no landing site: every disc of 0.50 m radius with clear ground has an obstruction "
                           "within the margin"),
              std::string::npos)
        << run.out;
}

// Issue 9's new flags are checked like the others, and the JSON says where the noise model's f B
// came from (the bundled scene's disparities).
TEST_F(AnalyzeCommand, MapFlagsAreCheckedAndTheNoiseModelReported) {
    for (const char* bad : {"--confidence 1", "--confidence 0", "--disparity-noise -1", "--focal-baseline -3",
                            "--max-tilt 0"}) {
        const CommandRun run = landsite("analyze " + kScene + " " + bad);
        EXPECT_EQ(run.status, 1) << bad << ": " << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << bad << ": " << run.out;
    }
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15 --vehicle-radius 0.25 --margin 0.1 --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["elevation_map"]["focal_baseline_source"], "data");
    EXPECT_NEAR(report["elevation_map"]["resolution_m"].get<double>(), 0.025, 1e-12);
    ASSERT_FALSE(report["sites"].empty());
    for (const auto& site : report["sites"]) EXPECT_GE(site["p_safe"].get<double>(), 0.99);
}

TEST_F(AnalyzeCommand, VehicleAndCriteriaFlagsAreCheckedAndReported) {
    CommandRun run = landsite("analyze " + kScene + " --grid 15x15 --up auto --criteria thesis --max-kurtosis 4 --json -");
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["criteria"]["name"], "thesis");
    EXPECT_EQ(report["criteria"]["up_auto"], true);
    EXPECT_DOUBLE_EQ(report["criteria"]["max_kurtosis"].get<double>(), 4.0);
    EXPECT_TRUE(report["ground"]["valid"].get<bool>());
    EXPECT_LT(report["ground"]["camera_tilt_deg"].get<double>(), 3.0);
    EXPECT_FALSE(report["sites"].empty());  // the thesis's criteria: every safe cell can be one
    EXPECT_EQ(report["sites"][0]["reasons"][0], "safe_cell");
    for (const std::string bad : {"--vehicle-radius 0", "--margin -1", "--criteria nasa", "--up sideways",
                                  "--max-kurtosis lots", "--max-kurtosis nan", "--up nan,0,1", "--max-step 0"}) {
        run = landsite("analyze " + kScene + " " + bad);
        EXPECT_NE(run.status, 0) << bad;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << bad << ": " << run.out;
    }
}

TEST_F(AnalyzeCommand, JsonOnStdoutIsTheWholeReport) {
    const CommandRun run = landsite("analyze " + kScene + " --grid 15x15 --json -" + kSmallVehicle);
    ASSERT_EQ(run.status, 0) << run.out;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["format"], "landsite.report/2");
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
    // The best site lies on the ground, 2.44 m below the camera, on a safe cell, its disc clear.
    const auto& best = report["sites"][0];
    EXPECT_NEAR(best["centroid"][2].get<double>(), 2.44, 0.03);
    const int k = best["row"].get<int>() * 15 + best["col"].get<int>();
    EXPECT_EQ(report["cells"][k]["verdict"], "safe");
    EXPECT_GE(best["clearance_m"].get<double>(), 0.25);
    EXPECT_GE(best["obstacle_distance_m"].is_null() ? 1e9 : best["obstacle_distance_m"].get<double>(), 0.35);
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

// synth's camera flags reach the scene (its truth file says what was made) and are checked.
TEST_F(AnalyzeCommand, SynthTakesTheCameraFlagsAndChecksThem) {
    const std::string scene = (dir_ / "road.ppm").string();
    CommandRun run = landsite("synth --scene road --height 1.6 --camera-pitch 80 --baseline 0.54 --focal 400 "
                              "--max-depth 20 --size 320x240 -o " + scene);
    ASSERT_EQ(run.status, 0) << run.out;
    std::ifstream in(dir_ / "road.truth.json");
    const auto truth = nlohmann::json::parse(in);
    EXPECT_DOUBLE_EQ(truth["camera_pitch_deg"].get<double>(), 80.0);
    EXPECT_DOUBLE_EQ(truth["camera"]["baseline_m"].get<double>(), 0.54);
    EXPECT_DOUBLE_EQ(truth["camera"]["focal_px"].get<double>(), 400.0);
    EXPECT_DOUBLE_EQ(truth["max_depth_m"].get<double>(), 20.0);
    EXPECT_NEAR(truth["up"][1].get<double>(), -std::sin(landsite::radians(80.0)), 1e-9);
    for (const char* bad : {"--camera-pitch 95", "--baseline 0", "--focal -1", "--max-depth 0", "--scene bridge"}) {
        run = landsite(std::string("synth ") + bad + " -o " + (dir_ / "x.ppm").string());
        EXPECT_EQ(run.status, 1) << bad << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << bad << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << bad << "\n" << run.out;
    }
}

// Issue 13, items 9 and 11: eight parallel `synth -o DIR` lost six data sets and four parallel
// `capture -o DIR` aborted three; `--points 0` wrote the large scene's 214,971 points.
TEST_F(AnalyzeCommand, ParallelWritersIntoOneFolderEachKeepTheirFiles) {
    const std::string binary = std::string(LANDSITE_BINARY_DIR) + "/landsite";
    const fs::path synth = dir_ / "synth", capture = dir_ / "capture";
    fs::create_directory(synth);
    std::string script;
    for (int k = 1; k <= 8; ++k)
        script += binary + " synth --size 160x120 --seed " + std::to_string(k) + " -o " + synth.string() + " >/dev/null & ";
    for (int k = 1; k <= 4; ++k)
        script += binary + " capture --source sim --sim-size 160x120 --frames 1 -q -o " + capture.string() + " & ";
    ASSERT_EQ(std::system(("sh -c '" + script + "wait' 2>&1").c_str()), 0);
    int data_sets = 0, truths = 0, labels = 0;
    for (const auto& entry : fs::directory_iterator(synth)) {
        const std::string name = entry.path().filename().string();
        data_sets += name.size() > 4 && name.substr(name.size() - 4) == ".ppm";
        truths += name.find(".truth.json") != std::string::npos;
        labels += name.find(".labels.pgm") != std::string::npos;
        if (name.size() > 4 && name.substr(name.size() - 4) == ".ppm") {
            EXPECT_NO_THROW((void)landsite::readDataSet(entry.path())) << name;
        }
    }
    EXPECT_EQ(data_sets, 8);
    EXPECT_EQ(truths, 8);
    EXPECT_EQ(labels, 8);
    int frames = 0;
    for (const auto& entry : fs::directory_iterator(capture)) {
        ++frames;
        EXPECT_NO_THROW((void)landsite::readDataSet(entry.path())) << entry.path();
    }
    EXPECT_EQ(frames, 4);

    // A camera frame's size is not a grid's: 1280x720 is fine, the form says WIDTHxHEIGHT.
    const CommandRun wide = landsite("capture --source sim --sim-size 1280x720 --frames 1 -q");
    EXPECT_EQ(wide.status, 0) << wide.out;
    const CommandRun bad = landsite("capture --source sim --sim-size 1280x0 --frames 1 -q");
    EXPECT_EQ(bad.status, 1) << bad.out;
    EXPECT_EQ(bad.out, "landsite: error: --sim-size: each of the two numbers must be 1 to 16384, got '1280x0'\n");

    const CommandRun run = landsite("synth --scene large --points 0 -o " + (dir_ / "p.ppm").string());
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_EQ(run.out, "landsite: error: --points must be at least 1 (leave it out for the scene's own count), got 0\n");
    EXPECT_FALSE(fs::exists(dir_ / "p.ppm"));
}

// --up sidecar: the vertical of each data set from its .up file (an IMU's): a forward-looking road
// scene is 80 degrees off the optical axis and gets its sites; no file, or a bad one, is one line.
TEST_F(AnalyzeCommand, TheVerticalComesFromTheDataSetsSidecar) {
    const std::string scene = (dir_ / "road.ppm").string();
    CommandRun run = landsite("synth --scene road --height 1.6 --camera-pitch 80 --baseline 0.54 --max-depth 20 -o " + scene);
    ASSERT_EQ(run.status, 0) << run.out;
    run = landsite("analyze " + scene + " --up sidecar");
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("road.up: no vertical file"), std::string::npos) << run.out;
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
    std::ofstream(dir_ / "road.up") << "# the truth's, as an IMU would give it\n0 -0.984807753 -0.173648178\n";
    run = landsite("analyze " + scene + " --up sidecar");
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("tilted 80.0 deg"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("  1. ("), std::string::npos) << run.out;
    std::ofstream(dir_ / "road.up") << "0 0 0\n";
    run = landsite("analyze " + scene + " --up sidecar");
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("zero length"), std::string::npos) << run.out;
    // Camera frames have no sidecar.
    run = landsite("capture --source sim --frames 1 --up sidecar");
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("--up sidecar"), std::string::npos) << run.out;
}

// A FIFO with no writer would block open() for ever: every input a user names is refused at once
// when it is not a regular file (issue 13).
TEST_F(AnalyzeCommand, FifosAreRefusedNotWaitedOn) {
    const fs::path pipe = dir_ / "pipe.ppm";
    ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
    fs::copy_file(kScene, dir_ / "scene.ppm");
    ASSERT_EQ(::mkfifo((dir_ / "scene.up").c_str(), 0600), 0);
    fs::create_directory(dir_ / "descent");
    fs::copy_file(kScene, dir_ / "descent" / "1.ppm");
    const fs::path calib = dir_ / "calib.txt";
    std::ofstream(calib) << "cam0=[500 0 100; 0 500 60; 0 0 1]\ncam1=[500 0 100; 0 500 60; 0 0 1]\nbaseline=100\n"
                            "width=200\nheight=120\n";
    const std::string p = pipe.string();
    const std::string cases[] = {
        "analyze " + p,
        "analyze " + (dir_ / "scene.ppm").string() + " --up sidecar",
        "analyze --sequence " + (dir_ / "descent").string() + " --poses " + p,
        "stereo " + p + " " + p + " --calib " + calib.string() + " -o " + (dir_ / "out.ppm").string(),
        "stereo " + kScene + " " + kScene + " --calib " + p + " -o " + (dir_ / "out.ppm").string(),
        "calibrate " + p + " -o " + (dir_ / "calib.yml").string(),
    };
    for (const std::string& args : cases) {
        const CommandRun run = landsite(args, 20);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;  // 124: it waited on the FIFO
        EXPECT_NE(run.out.find("FIFO"), std::string::npos) << args << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << args << "\n" << run.out;
    }
}

// The argument parser's own errors read like every other: one line, the prefix, exit status 1
// (they were CLI11's two lines and exit codes 104 to 114); --help and --version still exit 0.
TEST_F(AnalyzeCommand, ArgumentErrorsAreOneLineAndExitOne) {
    const std::string cases[] = {
        "analyze " + kScene + " --min-points 99999999999",  // range-checked, never wrapped
        "evaluate --seeds 4294967297",
        "analyze " + kScene + " --no-such-flag",
        "stereo a.png b.png",  // --calib is required
        "no-such-command",
    };
    for (const std::string& args : cases) {
        const CommandRun run = landsite(args);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << args << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << args << "\n" << run.out;
    }
    EXPECT_EQ(landsite("analyze --help").status, 0);
    EXPECT_EQ(landsite("--version").status, 0);
    const CommandRun bare = landsite("");
    EXPECT_EQ(bare.status, 1);
    EXPECT_NE(bare.out.find("Usage: landsite"), std::string::npos) << bare.out;
}

// --force replaces an output, never an input, and two outputs never share a file (issue 13, item 6):
// each such request is refused before any work, and every file is left as it was.
TEST_F(AnalyzeCommand, OutputsNeverReplaceInputsOrEachOther) {
    const fs::path scene = dir_ / "scene.ppm";
    fs::copy_file(kScene, scene);
    const auto before = fs::file_size(scene);
    const std::string s = scene.string(), out = (dir_ / "x.out").string();
    fs::create_symlink(scene, dir_ / "alias.ppm");
    const std::string cases[] = {
        "analyze " + s + " --overlay-ppm " + s + " --force",
        "analyze " + s + " --json " + (dir_ / "alias.ppm").string() + " --force",  // the same file by a link
        "analyze " + s + " --json " + out + " --csv " + out + " --force",
        "analyze " + s + " --json - --csv -",
        "render " + s + " -o " + s + " --force",
        "stereo " + kScene + " " + s + " --calib " + kScene + " -o " + s + " --force",
        "calibrate " + s + " " + kScene + " -o " + s + " --force",
        "capture --source replay:" + dir_.string() + " -o " + dir_.string() + "/ --frames 1",  // would replay itself
    };
    for (const std::string& args : cases) {
        const CommandRun run = landsite(args);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: ", 0), 0u) << args << "\n" << run.out;
        EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << args << "\n" << run.out;
    }
    EXPECT_EQ(fs::file_size(scene), before);
    EXPECT_NO_THROW((void)landsite::readDataSet(scene));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_NE(landsite(cases[0]).out.find("is the scene it reads"), std::string::npos);
    EXPECT_NE(landsite(cases[2]).out.find("--json and --csv would both write"), std::string::npos);
}

// Issue 13, item 7: `--json new.json --csv EXISTING.csv` wrote new.json and then failed, and a
// missing output folder was found only after the analysis. Every output is checked before any
// work (a broken scene is not even read), and the outputs appear as a set or not at all.
TEST_F(AnalyzeCommand, OutputsAreCheckedBeforeTheWorkAndWrittenAllOrNothing) {
    const std::string json = (dir_ / "new.json").string(), csv = (dir_ / "old.csv").string();
    std::ofstream(csv) << "kept";
    CommandRun run = landsite("analyze " + kScene + " -q --json " + json + " --csv " + csv);
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_EQ(run.out, "landsite: error: " + csv + " (--csv): already exists; add --force to replace it\n");
    EXPECT_FALSE(fs::exists(json));

    std::ofstream(dir_ / "broken.ppm") << "P6\n#time=1\n";
    const std::string nowhere = (dir_ / "no" / "such" / "r.json").string();
    run = landsite("analyze " + (dir_ / "broken.ppm").string() + " -q --overlay " + (dir_ / "o.png").string() +
                   " --json " + nowhere);
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_EQ(run.out, "landsite: error: " + nowhere + " (--json): no folder " + (dir_ / "no" / "such").string() + "\n");
    EXPECT_FALSE(fs::exists(dir_ / "o.png"));

    // The overlay cannot be written (a folder stands at its name): the JSON and CSV are not either.
    fs::create_directory(dir_ / "o.ppm");
    run = landsite("analyze " + kScene + " -q --force --json " + json + " --csv " + csv + " --overlay-ppm " +
                   (dir_ / "o.ppm").string());
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_NE(run.out.find("is a folder, not a file to write"), std::string::npos) << run.out;
    EXPECT_FALSE(fs::exists(json));
    std::ifstream in(csv);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "kept");
}

// Issue 13, item 10: a request that cannot fit is refused before the work with its size, and
// nothing is written; one that fits says what it takes when that is large.
TEST_F(AnalyzeCommand, ARequestThatCannotFitIsRefusedWithItsSize) {
    const std::string json = (dir_ / "r.json").string();
    const std::string binary = std::string(LANDSITE_BINARY_DIR) + "/landsite";
    const std::string command = "sh -c 'ulimit -v 250000; " + binary + " analyze " + kScene +
                                " --grid 1000x1000 -q --json " + json + "' 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    std::array<char, 512> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
    const int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 1) << out;
    EXPECT_EQ(out.rfind("landsite: error: a 1000x1000 grid on 51716 points needs about 3", 0), 0u) << out;
    EXPECT_NE(out.find(" MB of memory, but "), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(fs::exists(json));

    const CommandRun run = landsite("analyze " + kScene + " --grid 1000x1000 -q");
    EXPECT_EQ(run.status, 0) << run.out;
    EXPECT_EQ(run.out, "landsite: a 1000x1000 grid on 51716 points needs about 311 MB of memory\n");
}

// A file name that is not UTF-8 (Latin-1's e-acute, 0xE9) once stopped the JSON report with an
// internal error and nothing written: the report is written, the byte replaced by U+FFFD.
TEST_F(AnalyzeCommand, AFileNameThatIsNotUtf8StillGetsItsReport) {
    const fs::path scene = dir_ / "caf\xe9.ppm";
    fs::copy_file(kScene, scene);
    const std::string json = (dir_ / "r.json").string();
    const CommandRun run = landsite("analyze '" + scene.string() + "' --grid 15x15 -q --json " + json);
    ASSERT_EQ(run.status, 0) << run.out;
    std::ifstream in(json);
    const auto report = nlohmann::json::parse(in);  // valid UTF-8, or this throws
    const std::string name = report["scene"]["path"].get<std::string>();
    EXPECT_NE(name.find("caf\xef\xbf\xbd.ppm"), std::string::npos) << name;
}

TEST_F(AnalyzeCommand, BadInputGivesOneLineAndExitOne) {
    std::ofstream(dir_ / "bad.ppm") << "P6\n#time=1\n#pointcount=1000000000000\n";
    const std::string cases[] = {
        "analyze " + (dir_ / "missing.ppm").string(),
        "analyze " + (dir_ / "bad.ppm").string(),
        "analyze " + dir_.string(),
        "analyze " + kScene + " --grid 0x30",
        "analyze " + kScene + " --grid banana",
        "analyze " + kScene + " --grid 4294967326x30",  // wrapped to 30x30 by sscanf once
        "analyze " + kScene + " --grid 99999999999x1",
        "analyze " + kScene + " --grid 30x30x30",
        "render " + kScene + " --size 99999999999x1 -o " + (dir_ / "r.png").string(),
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
    // A number too large for the grid is named as given, never wrapped.
    EXPECT_NE(landsite("analyze " + kScene + " --grid 99999999999x1").out.find("'99999999999x1'"), std::string::npos);
}

}  // namespace
