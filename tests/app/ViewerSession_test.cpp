// The viewer without its window: loading and re-analysis off the caller's thread, a bad file
// leaving the scene on show, the home pose fitted on load, saving without overwriting.
#include "landsite/app/ViewerSession.h"

#include <algorithm>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "TestScene.h"
#include "landsite/core/Error.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/PointCloudFile.h"
#include "landsite/render/Camera.h"

namespace landsite::app {
namespace {

AnalysisOptions fiveByFive() {
    AnalysisOptions o;
    o.rows = 5;
    o.cols = 5;
    o.threads = 1;
    return o;
}

// Waits for the workers and takes what they finished, as the window's next frame would.
ViewerSession::Changes settle(ViewerSession& session) {
    ViewerSession::Changes all;
    for (int k = 0; k < 3; ++k) {  // a load may queue an analysis when it is taken
        session.waitIdle();
        const auto changes = session.poll();
        all.scene |= changes.scene;
        all.analysis |= changes.analysis;
    }
    return all;
}

class ViewerSessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        scene_path = folder / "ramp.ppm";
        writeDataSet(test::makeRampScene(), scene_path);
    }
    test::TempFolder folder;
    std::filesystem::path scene_path;
};

TEST_F(ViewerSessionTest, OpeningRunsInTheBackgroundAndFitsTheHomePose) {
    ViewerSession session(fiveByFive(), folder.path());
    session.setAspect(2.0f);
    session.view().selection = {{0, 0}};
    session.view().camera.yaw = 40.0f;
    session.open(scene_path);
    EXPECT_EQ(session.scene(), nullptr);  // nothing until poll() takes it
    const auto changes = settle(session);
    EXPECT_TRUE(changes.scene);
    EXPECT_TRUE(changes.analysis);
    ASSERT_NE(session.scene(), nullptr);
    ASSERT_NE(session.analysis(), nullptr);
    EXPECT_EQ(session.scene()->points.size(), test::makeRampScene().points.size());
    EXPECT_EQ(session.analysis()->rows(), 5);
    EXPECT_EQ(session.sceneName(), "ramp.ppm");
    EXPECT_GT(session.loadMs(), 0.0);

    const CameraPose fitted = fitCameraToScene(*session.scene(), 2.0f, 45.0f);
    EXPECT_FLOAT_EQ(session.view().home.z, fitted.z);
    EXPECT_FLOAT_EQ(session.view().home.pivot_x, fitted.pivot_x);
    EXPECT_FLOAT_EQ(session.view().camera.z, fitted.z);
    EXPECT_FLOAT_EQ(session.view().camera.yaw, 0.0f);
    EXPECT_TRUE(session.view().selection.empty());  // a new scene starts unselected
    EXPECT_FALSE(session.loadProgress());
    ASSERT_FALSE(session.messages().empty());
    EXPECT_FALSE(session.messages().back().error);
    EXPECT_NE(session.messages().back().text.find("opened ramp.ppm"), std::string::npos);

    // The test scene is flat in the middle and steep on the right.
    EXPECT_EQ(session.analysis()->cell(2, 2).verdict, Verdict::Safe);
    EXPECT_EQ(session.analysis()->cell(2, 4).verdict, Verdict::Unsafe);
}

// The panel's Open and a dropped file take PCD and PLY clouds as they take data sets (issue 12).
TEST_F(ViewerSessionTest, OpensPcdAndPlyCloudsAsDataSets) {
    for (const char* name : {"ramp.pcd", "ramp.ply"}) {
        const std::filesystem::path cloud = folder / name;
        const std::string bytes = cloud.extension() == ".pcd" ? formatPcd(test::makeRampScene()) : formatPly(test::makeRampScene());
        std::ofstream(cloud, std::ios::binary) << bytes;
        ViewerSession session(fiveByFive(), folder.path());
        session.open(cloud);
        settle(session);
        ASSERT_NE(session.scene(), nullptr) << name << ": " << session.messages().back().text;
        EXPECT_EQ(session.scene()->points.size(), test::makeRampScene().points.size()) << name;
        EXPECT_EQ(session.analysis()->cell(2, 2).verdict, Verdict::Safe) << name;
        EXPECT_EQ(session.analysis()->cell(2, 4).verdict, Verdict::Unsafe) << name;
    }
}

TEST_F(ViewerSessionTest, AFileThatFailsToLoadLeavesTheSceneAndSaysWhy) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    const Scene* shown = session.scene();
    ASSERT_NE(shown, nullptr);
    const auto broken = folder / "broken.ppm";
    std::ofstream(broken) << "P6\n#pointcount=3\n#1 2 3\n";
    session.open(broken);
    settle(session);
    EXPECT_EQ(session.scene(), shown);
    EXPECT_EQ(session.sceneName(), "ramp.ppm");
    ASSERT_FALSE(session.messages().empty());
    EXPECT_TRUE(session.messages().back().error);
    EXPECT_NE(session.messages().back().text.find("broken.ppm"), std::string::npos);

    session.open(folder / "missing.ppm");
    settle(session);
    EXPECT_EQ(session.scene(), shown);
    EXPECT_NE(session.messages().back().text.find("missing.ppm"), std::string::npos);
}

TEST_F(ViewerSessionTest, NewLimitsReanalyseTheScene) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    ASSERT_EQ(session.analysis()->cell(2, 4).verdict, Verdict::Unsafe);
    const GridAnalysis* before = session.analysis();
    const Scene* scene = session.scene();

    AnalysisOptions steep = session.options();
    steep.max_slope_deg = 60;
    steep.max_neighbor_deg = 60;
    session.setOptions(steep);
    const auto changes = settle(session);
    EXPECT_TRUE(changes.analysis);
    EXPECT_FALSE(changes.scene);
    EXPECT_EQ(session.scene(), scene);  // the same scene, analysed again
    EXPECT_NE(session.analysis(), before);
    EXPECT_DOUBLE_EQ(session.analysis()->options.max_slope_deg, 60.0);
    EXPECT_EQ(session.analysis()->cell(2, 4).verdict, Verdict::Safe);  // 40 degrees < 60
}

TEST_F(ViewerSessionTest, TheLastOfManyQuickChangesWins) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    AnalysisOptions o = session.options();
    for (int rows = 2; rows <= 9; ++rows) {
        o.rows = rows;
        session.setOptions(o);
    }
    settle(session);
    EXPECT_EQ(session.analysis()->rows(), 9);
    EXPECT_EQ(session.analysis()->cells.size(), 9u * 5u);
}

TEST_F(ViewerSessionTest, LimitsChangedDuringALoadApplyToTheLoadedScene) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    AnalysisOptions o = session.options();
    o.cols = 7;
    session.setOptions(o);  // no scene yet: remembered, applied when the load lands
    settle(session);
    ASSERT_NE(session.analysis(), nullptr);
    EXPECT_EQ(session.analysis()->cols(), 7);
}

TEST_F(ViewerSessionTest, BadLimitsAreRefusedWithAMessage) {
    ViewerSession session(fiveByFive(), folder.path());
    AnalysisOptions bad = session.options();
    bad.rows = 0;
    session.setOptions(bad);
    EXPECT_EQ(session.options().rows, 5);
    ASSERT_FALSE(session.messages().empty());
    EXPECT_TRUE(session.messages().back().error);
    EXPECT_NE(session.messages().back().text.find("--grid"), std::string::npos);
}

TEST_F(ViewerSessionTest, AGridChangeDropsSelectedCellsOutsideIt) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    session.view().selection = {{1, 1}, {4, 4}};
    AnalysisOptions o = session.options();
    o.rows = o.cols = 3;
    session.setOptions(o);
    settle(session);
    EXPECT_EQ(session.view().selection, (std::set<CellId>{{1, 1}}));
}

TEST_F(ViewerSessionTest, SaveWritesATimestampedDataSetAndNeverOverwrites) {
    ViewerSession session(fiveByFive(), folder.path());
    EXPECT_FALSE(session.save());  // nothing open
    EXPECT_TRUE(session.messages().back().error);
    session.open(scene_path);
    settle(session);
    const auto first = session.save();
    const auto second = session.save();
    ASSERT_TRUE(first);
    ASSERT_TRUE(second);
    EXPECT_NE(*first, *second);
    EXPECT_EQ(first->parent_path(), folder.path());
    EXPECT_EQ(first->filename(), "1215000000.ppm");
    const Scene again = readDataSet(*second);
    EXPECT_EQ(again.points.size(), session.scene()->points.size());
    EXPECT_EQ(again.timestamp, 1215000000);
}

TEST_F(ViewerSessionTest, CaptureSaysThereIsNoSource) {
    ViewerSession session(fiveByFive(), folder.path());
    session.capture();
    ASSERT_FALSE(session.messages().empty());
    EXPECT_EQ(session.messages().back().text, "no capture source configured (use --source)");
    EXPECT_TRUE(session.messages().back().error);
}

// The simulated rig, small and without supersampling so that a frame takes milliseconds.
CaptureSetup smallSim() {
    CaptureSetup setup;
    setup.source = "sim";
    setup.source_options.sim.width = 160;
    setup.source_options.sim.height = 120;
    setup.source_options.sim.supersample = 1;
    setup.source_options.sim.repeat = true;
    return setup;
}

TEST_F(ViewerSessionTest, CaptureWithTheSimRigReplacesTheSceneAndAnalysesIt) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    const Scene* ramp = session.scene();
    ASSERT_NE(ramp, nullptr);
    ASSERT_TRUE(session.setCaptureSource(smallSim()));
    EXPECT_TRUE(session.hasCaptureSource());
    session.capture();
    const auto changes = settle(session);
    EXPECT_TRUE(changes.scene);
    ASSERT_NE(session.scene(), nullptr);
    ASSERT_NE(session.analysis(), nullptr);
    EXPECT_NE(session.scene(), ramp);
    EXPECT_EQ(session.scene()->width(), 160);
    EXPECT_EQ(session.scene()->height(), 120);
    EXPECT_GT(session.scene()->points.size(), 1000u);  // the stereo pipeline gave a cloud
    EXPECT_EQ(session.analysis()->rows(), 5);
    EXPECT_GT(session.analysis()->count(Verdict::Safe) + session.analysis()->count(Verdict::Unsafe), 0);
    EXPECT_EQ(session.capturedFrames(), 1u);
    EXPECT_GT(session.captureTimes().match_ms, 0.0);
    EXPECT_GT(session.captureTimes().analyse_ms, 0.0);
    ASSERT_FALSE(session.messages().empty());
    EXPECT_FALSE(session.messages().back().error) << session.messages().back().text;
    EXPECT_EQ(session.messages().back().text.rfind("captured ", 0), 0u) << session.messages().back().text;
}

TEST_F(ViewerSessionTest, AReplayedDataSetIsShownThenTheEndOfTheReplayLeavesIt) {
    const auto replay = folder.path() / "replay";
    std::filesystem::create_directory(replay);
    Scene other = test::makeRampScene();
    other.points.resize(other.points.size() / 2);
    writeDataSet(other, replay / "half.ppm");

    ViewerSession session(fiveByFive(), folder.path());
    CaptureSetup setup;
    setup.source = "replay:" + replay.string();
    ASSERT_TRUE(session.setCaptureSource(setup));
    session.capture();
    settle(session);
    ASSERT_NE(session.scene(), nullptr);
    EXPECT_EQ(session.scene()->points.size(), other.points.size());
    EXPECT_DOUBLE_EQ(session.captureTimes().match_ms, 0.0);  // no stereo stage for a data set
    const Scene* shown = session.scene();

    session.capture();  // the folder held one item
    settle(session);
    EXPECT_EQ(session.scene(), shown);
    ASSERT_FALSE(session.messages().empty());
    EXPECT_TRUE(session.messages().back().error);
    EXPECT_NE(session.messages().back().text.find("no more frames"), std::string::npos)
        << session.messages().back().text;
}

// A source whose frame fails with a DeviceError is closed and opened anew by the next C, as an
// unplugged camera must be (its handle never works again; UvcCameraViewer_test.cpp unplugs and
// replugs an emulated one): here a looping replay whose one data set is deleted, then written back.
TEST_F(ViewerSessionTest, ASourceThatFailsWithADeviceErrorIsClosedAndTheNextCaptureOpensItAgain) {
    const auto replay = folder.path() / "replay";
    std::filesystem::create_directory(replay);
    writeDataSet(test::makeRampScene(), replay / "one.ppm");
    ViewerSession session(fiveByFive(), folder.path());
    CaptureSetup setup;
    setup.source = "replay:" + replay.string();
    setup.source_options.loop = true;
    ASSERT_TRUE(session.setCaptureSource(setup));
    session.capture();
    settle(session);
    ASSERT_NE(session.scene(), nullptr);
    const Scene* shown = session.scene();

    std::filesystem::remove(replay / "one.ppm");
    session.capture();
    settle(session);
    EXPECT_EQ(session.scene(), shown);
    EXPECT_FALSE(session.hasCaptureSource()) << "the failed source is closed";
    ASSERT_FALSE(session.messages().empty());
    const StatusMessage failed = session.messages().back();
    EXPECT_TRUE(failed.error);
    EXPECT_NE(failed.text.find("none of its 1 items can be read any more"), std::string::npos) << failed.text;
    EXPECT_NE(failed.text.find("; C or L opens replay:" + replay.string() + " again"), std::string::npos) << failed.text;

    writeDataSet(test::makeRampScene(), replay / "one.ppm");
    session.capture();
    settle(session);
    EXPECT_TRUE(session.hasCaptureSource());
    EXPECT_NE(session.scene(), shown) << "a frame from the source opened again";
    EXPECT_EQ(session.capturedFrames(), 2u) << "the count goes on across the reopening";
    const auto opened = std::count_if(session.messages().begin(), session.messages().end(),
                                      [](const StatusMessage& m) { return m.text.rfind("capture source: ", 0) == 0; });
    EXPECT_EQ(opened, 2) << "opened at the start and again by the third C";
    EXPECT_FALSE(session.messages().back().error) << session.messages().back().text;
}

TEST_F(ViewerSessionTest, AnUnavailableSourceKeepsTheSceneAndCaptureRepeatsWhy) {
    ViewerSession session(fiveByFive(), folder.path());
    session.open(scene_path);
    settle(session);
    const Scene* ramp = session.scene();
    CaptureSetup setup;
    setup.source = "replay:" + (folder.path() / "missing").string();
    EXPECT_FALSE(session.setCaptureSource(setup));
    EXPECT_FALSE(session.hasCaptureSource());
    ASSERT_FALSE(session.messages().empty());
    const StatusMessage why = session.messages().back();
    EXPECT_TRUE(why.error);
    EXPECT_NE(why.text.find("missing"), std::string::npos) << why.text;

    session.capture();
    settle(session);
    EXPECT_EQ(session.scene(), ramp);
    EXPECT_EQ(session.messages().back().text, why.text);
    session.setLive(true);
    EXPECT_FALSE(session.live());
    EXPECT_EQ(session.messages().back().text, why.text);
}

TEST_F(ViewerSessionTest, LiveModeDeliversSuccessiveFramesWithStageTimes) {
    ViewerSession session(fiveByFive(), folder.path());
    ASSERT_TRUE(session.setCaptureSource(smallSim()));
    EXPECT_FALSE(session.live());  // off until asked for
    session.setLive(true);
    EXPECT_TRUE(session.live());
    std::vector<const Scene*> seen;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (session.capturedFrames() < 3 && std::chrono::steady_clock::now() < give_up) {
        if (session.poll().scene) seen.push_back(session.scene());
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_EQ(session.capturedFrames(), 3u);
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_NE(seen[0], seen[1]);
    EXPECT_NE(seen[1], seen[2]);
    EXPECT_GT(session.liveFps(), 0.0);
    EXPECT_GT(session.captureTimes().capture_ms, 0.0);
    EXPECT_GT(session.captureTimes().rectify_ms + session.captureTimes().match_ms, 0.0);
    EXPECT_GT(session.captureTimes().reproject_ms, 0.0);
    EXPECT_GT(session.captureTimes().analyse_ms, 0.0);

    session.setLive(false);
    EXPECT_FALSE(session.live());
    settle(session);  // the frame in flight may still arrive; no more are asked for
    const std::uint64_t frames = session.capturedFrames();
    settle(session);
    EXPECT_EQ(session.capturedFrames(), frames);
}

TEST_F(ViewerSessionTest, LiveFramesShowTheMemorysSites) {
    // Two frames of the same ground; in the second the ground under the first frame's best site
    // has no points (unknown), which moves that frame's own best site.
    const Scene first = test::makeRampScene(200, 150, 1215000001, 7);
    const GridAnalysis first_alone = analyzeScene(first, fiveByFive());
    ASSERT_FALSE(first_alone.sites.empty());
    const auto seen_at = first_alone.camera.project(first_alone.sites[0].centroid);
    ASSERT_TRUE(seen_at.has_value());
    Scene second = test::makeRampScene(200, 150, 1215000002, 8);
    std::erase_if(second.points, [&](const Point& p) {
        return std::abs(p.i - seen_at->x()) < 12 && std::abs(p.j - seen_at->y()) < 12;
    });
    const GridAnalysis second_alone = analyzeScene(second, fiveByFive());
    for (const LandingSite& site : second_alone.sites)
        ASSERT_GT((site.ground - first_alone.sites[0].ground).norm(), 0.3);

    const auto replay = folder.path() / "descent";
    std::filesystem::create_directory(replay);
    writeDataSet(first, replay / "1.ppm");
    writeDataSet(second, replay / "2.ppm");
    ViewerSession session(fiveByFive(), folder.path());
    CaptureSetup setup;
    setup.source = "replay:" + replay.string();
    ASSERT_TRUE(session.setCaptureSource(setup));
    session.setLive(true);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (session.capturedFrames() < 2 && std::chrono::steady_clock::now() < give_up) {
        session.poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_EQ(session.capturedFrames(), 2u);
    EXPECT_EQ(session.memory().frames(), 2);
    ASSERT_NE(session.analysis(), nullptr);
    ASSERT_FALSE(session.analysis()->sites.empty());
    // The memory still holds the first frame's heights there: the first frame's choice stands.
    const LandingSite& shown = session.analysis()->sites[0];
    EXPECT_LT((shown.ground - first_alone.sites[0].ground).norm(), 0.05);
    EXPECT_EQ(shown.rank, 1);
    EXPECT_GE(shown.row, 0);
    settle(session);  // the replay has ended: live mode goes off

    session.setLive(true);  // a fresh descent forgets the last
    EXPECT_EQ(session.memory().frames(), 0);
}

TEST(ViewerSession, BadStartingLimitsThrow) {
    AnalysisOptions bad;
    bad.max_slope_deg = 0;
    EXPECT_THROW(ViewerSession(bad, "."), OptionsError);
}

}  // namespace
}  // namespace landsite::app
