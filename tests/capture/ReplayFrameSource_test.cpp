#include "landsite/capture/ReplayFrameSource.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/TempFolder.h"
#include "landsite/core/Error.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/io/DataSet.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

struct TempDir {
    test::TempFolder folder;
    const fs::path& path = folder.path();
    // An image whose every pixel is `value`, so a test can tell frames apart.
    void image(const fs::path& name, int value, cv::Size size = {16, 8}) const {
        fs::create_directories((path / name).parent_path());
        cv::imwrite((path / name).string(), cv::Mat(size, CV_8U, cv::Scalar(value)));
    }
};

TEST(ReplayFrameSource, NaturalOrder) {
    EXPECT_TRUE(naturalLess("frame2", "frame10"));
    EXPECT_FALSE(naturalLess("frame10", "frame2"));
    EXPECT_TRUE(naturalLess("a9b", "a10a"));
    EXPECT_TRUE(naturalLess("1700000000", "1700000000-2"));
    EXPECT_TRUE(naturalLess("1700000000-2", "1700000000-10"));
    EXPECT_TRUE(naturalLess("abc", "abd"));
    EXPECT_FALSE(naturalLess("same", "same"));
}

TEST(ReplayFrameSource, LeftRightPairsPlayInNumericOrder) {
    TempDir dir;
    for (int k : {10, 2, 1}) {
        dir.image("left" + std::to_string(k) + ".png", k);
        dir.image("right" + std::to_string(k) + ".png", 100 + k);
    }
    dir.image("left7.png", 7);  // no right view: not a pair
    std::ofstream(dir.path / "notes.txt") << "not an image";
    ReplayFrameSource source(dir.path);
    EXPECT_NE(source.describe().find("3 stereo pairs"), std::string::npos) << source.describe();
    // Issue 13, item 11: the lone view was dropped without a word.
    EXPECT_EQ(source.warnings(), std::vector<std::string>{"1 image without its other view is left out: left7.png"});
    std::vector<int> seen;
    while (auto frame = source.next()) {
        seen.push_back(frame->left.at<uchar>(0, 0));
        EXPECT_EQ(frame->right.at<uchar>(0, 0), 100 + seen.back());
        EXPECT_GT(frame->timestamp, 1500000000);
    }
    EXPECT_EQ(seen, (std::vector<int>{1, 2, 10}));
    EXPECT_FALSE(source.next().has_value());  // stays ended
}

TEST(ReplayFrameSource, KitMiddleburyAndSuffixNamings) {
    TempDir kit;
    kit.image("I1_000001.png", 1);
    kit.image("I2_000001.png", 2);
    kit.image("I1_000000.png", 3);
    kit.image("I2_000000.png", 4);
    ReplayFrameSource k(kit.path);
    EXPECT_EQ(k.next()->left.at<uchar>(0, 0), 3);
    EXPECT_EQ(k.next()->right.at<uchar>(0, 0), 2);

    TempDir mb;  // one pair per scene folder, each with its calibration beside it
    mb.image("Piano/im0.png", 5);
    mb.image("Piano/im1.png", 6);
    mb.image("Adirondack/im0.png", 7);
    mb.image("Adirondack/im1.png", 8);
    mb.image("Adirondack/mask0nocc.png", 9);
    std::ofstream(mb.path / "Adirondack" / "calib.txt") << "cam0=[1 0 2; 0 1 3; 0 0 1]\n";
    ReplayFrameSource m(mb.path);
    auto first = m.next();
    EXPECT_EQ(first->left.at<uchar>(0, 0), 7);
    EXPECT_EQ(first->right.at<uchar>(0, 0), 8);
    EXPECT_EQ(fs::path(first->calibration_file).filename(), "calib.txt");
    EXPECT_EQ(first->name, "Adirondack/im0.png");
    auto second = m.next();
    EXPECT_EQ(second->left.at<uchar>(0, 0), 5);
    EXPECT_TRUE(second->calibration_file.empty());
    EXPECT_FALSE(m.next());

    TempDir sfx;
    sfx.image("shot3_left.png", 1);
    sfx.image("shot3_right.png", 2);
    sfx.image("shot12-left.jpg", 3);
    sfx.image("shot12-right.jpg", 4);
    ReplayFrameSource s(sfx.path);
    EXPECT_EQ(s.next()->left.at<uchar>(0, 0), 1);
    EXPECT_NEAR(s.next()->right.at<uchar>(0, 0), 4, 1);  // JPEG
}

TEST(ReplayFrameSource, DataSetsComeBackAsScenes) {
    TempDir dir;
    for (std::int64_t t : {1700000020, 1700000010}) {
        Scene scene;
        scene.timestamp = t;
        scene.image = Image(4, 3);
        Point p;
        p.z = 2.0f;
        p.i = 1;
        p.j = 2;
        scene.points.push_back(p);
        writeDataSetNumbered(scene, dir.path);
    }
    ReplayFrameSource source(dir.path);
    auto a = source.next();
    ASSERT_TRUE(a && a->scene);
    EXPECT_EQ(a->scene->timestamp, 1700000010);
    EXPECT_EQ(a->timestamp, 1700000010);
    EXPECT_TRUE(a->left.empty());
    auto b = source.next();
    ASSERT_TRUE(b && b->scene);
    EXPECT_EQ(b->scene->timestamp, 1700000020);
    ASSERT_EQ(b->scene->points.size(), 1u);
    EXPECT_FLOAT_EQ(b->scene->points[0].z, 2.0f);
}

TEST(ReplayFrameSource, LoopStartsAgain) {
    TempDir dir;
    dir.image("left1.png", 1);
    dir.image("right1.png", 2);
    ReplayFrameSource source(dir.path, /*loop=*/true);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(source.next());
}

// Frames deleted under a looping replay: each unreadable one is an InputError (a frame skipped),
// until a whole round has failed; then the source has nothing left to give, a DeviceError that
// ends the capture, instead of skipping for ever (issue 13, item 2). One readable frame resets it.
TEST(ReplayFrameSource, ALoopWhoseFramesAreGoneEnds) {
    TempDir dir;
    for (int k = 1; k <= 3; ++k) {
        dir.image("left" + std::to_string(k) + ".png", k);
        dir.image("right" + std::to_string(k) + ".png", k);
    }
    ReplayFrameSource source(dir.path, /*loop=*/true);
    ASSERT_TRUE(source.next());  // left1
    fs::remove(dir.path / "left2.png");
    EXPECT_THROW(source.next(), InputError);  // left2: gone, skipped
    ASSERT_TRUE(source.next());  // left3 reads: the count starts again
    fs::remove(dir.path / "left1.png");
    fs::remove(dir.path / "left3.png");
    EXPECT_THROW(source.next(), InputError);  // left1
    EXPECT_THROW(source.next(), InputError);  // left2
    try {
        source.next();  // left3: a whole round unreadable
        ADD_FAILURE() << "no DeviceError";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("none of its 3 items can be read"), std::string::npos) << e.what();
    }
}

TEST(ReplayFrameSource, EmptyAndMissingFoldersAreInputErrors) {
    TempDir dir;
    EXPECT_THROW(ReplayFrameSource{dir.path}, InputError);
    EXPECT_THROW(ReplayFrameSource{dir.path / "none"}, InputError);
    std::ofstream(dir.path / "file") << "x";
    EXPECT_THROW(ReplayFrameSource{dir.path / "file"}, InputError);
    // A pair whose image went bad after listing: the message names the file.
    dir.image("left1.png", 1);
    dir.image("right1.png", 2);
    ReplayFrameSource source(dir.path);
    std::ofstream(dir.path / "right1.png") << "broken";
    try {
        source.next();
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("right1.png"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace landsite
