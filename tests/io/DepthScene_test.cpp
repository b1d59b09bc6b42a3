#include "landsite/io/DepthScene.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "common/TempFolder.h"
#include "landsite/core/Error.h"
#include "landsite/io/PointCloudFile.h"

namespace landsite {
namespace {

using test::TempFolder;

const std::string kIntrinsics = "fx = 500\nfy = 480\ncx = 31.5\ncy = 23.5\n";

// A 64 x 48 depth frame of the ground 2.000 m away, a 0.25 m box at its middle, no depth on row 0.
void writeFrame(const TempFolder& folder, int depth_type = CV_16U) {
    cv::Mat depth(48, 64, depth_type, cv::Scalar(2000));
    depth(cv::Rect(24, 16, 16, 16)).setTo(1750);
    depth.row(0).setTo(0);
    cv::imwrite((folder / "frame-depth.png").string(), depth);
    cv::Mat color(48, 64, CV_8UC3, cv::Scalar(30, 60, 90));  // BGR
    cv::imwrite((folder / "frame-color.png").string(), color);
}

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string readError(const TempFolder& folder, const std::string& text) {
    writeText(folder / "f.depth", text);
    try {
        (void)readScene(folder / "f.depth");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(DepthScene, EveryPixelWithDepthIsAPointOfThePinhole) {
    TempFolder folder;
    writeFrame(folder);
    writeText(folder / "f.depth", std::string(kDepthSceneMagic) +
                                      "\ndepth = frame-depth.png\ncolor = frame-color.png  # the RGB camera\n" +
                                      kIntrinsics + "baseline = 0.05\ntime = 1239650120\n");
    const Scene s = readScene(folder / "f.depth");  // chosen by content, the name does not matter
    EXPECT_EQ(s.timestamp, 1239650120);
    ASSERT_EQ(s.width(), 64);
    ASSERT_EQ(s.height(), 48);
    ASSERT_EQ(s.points.size(), 64u * 47u);  // row 0 has no depth
    const Point& first = s.points.front();
    EXPECT_EQ(first.i, 1);
    EXPECT_EQ(first.j, 0);
    EXPECT_FLOAT_EQ(first.z, 2.0f);
    EXPECT_NEAR(first.x, (0 - 31.5) * 2.0 / 500, 1e-6);
    EXPECT_NEAR(first.y, (1 - 23.5) * 2.0 / 480, 1e-6);
    EXPECT_EQ(first.r, 90);  // the colour image's red (written as BGR)
    EXPECT_EQ(first.b, 30);
    EXPECT_EQ(first.d, std::lround(500 * 0.05 / 2.0 * 256));
    const Point& box = s.points[(24 - 1) * 64 + 32];
    EXPECT_EQ(box.i, 24);
    EXPECT_EQ(box.j, 32);
    EXPECT_FLOAT_EQ(box.z, 1.75f);
    EXPECT_EQ(s.image.rgb[0], 90);  // pixels without depth keep their colour
}

TEST(DepthScene, TumScaleAndNoColourOrBaseline) {
    TempFolder folder;
    writeFrame(folder);
    writeText(folder / "f.depth", std::string(kDepthSceneMagic) + "\ndepth = frame-depth.png\n" + kIntrinsics +
                                      "depth_scale = 5000\n");
    const Scene s = readScene(folder / "f.depth");
    ASSERT_FALSE(s.points.empty());
    EXPECT_FLOAT_EQ(s.points.front().z, 0.4f);
    EXPECT_EQ(s.points.front().r, 255);  // white without a colour image
    EXPECT_EQ(s.points.front().d, 0);    // no baseline: the disparity is unknown
    EXPECT_GT(s.timestamp, 1500000000);  // the depth file's time
}

TEST(DepthScene, BadFilesEachGetTheirError) {
    TempFolder folder;
    writeFrame(folder);
    const std::string name = (folder / "f.depth").string();
    const std::string head = std::string(kDepthSceneMagic) + "\n";
    EXPECT_EQ(readError(folder, head + "depth = frame-depth.png\nfx = 500\n"), name + ": fx, fy, cx and cy are all needed");
    EXPECT_EQ(readError(folder, head + kIntrinsics), name + ": no 'depth = FILE' line");
    EXPECT_EQ(readError(folder, head + "depth = frame-depth.png\n" + kIntrinsics + "focal = 3\n"),
              name + ": line 7: unknown key 'focal' (depth, color, fx, fy, cx, cy, depth_scale, baseline, time)");
    EXPECT_EQ(readError(folder, head + "depth = frame-depth.png\nfx = -5\nfy = 1\ncx = 0\ncy = 0\n"),
              name + ": line 3: fx must be a positive number, got '-5'");
    EXPECT_EQ(readError(folder, head + "depth = d\x01.png\n" + kIntrinsics),
              name + ": line 2: depth = 'd\\x01.png' is not a file name");
    // A missing image is named (paths are relative to the .depth file's folder).
    EXPECT_EQ(readError(folder, head + "depth = missing.png\n" + kIntrinsics),
              name + ": " + (folder / "missing.png").string() + ": no such file");
    cv::imwrite((folder / "small-color.png").string(), cv::Mat(10, 10, CV_8UC3));
    EXPECT_EQ(readError(folder, head + "depth = frame-depth.png\ncolor = small-color.png\n" + kIntrinsics),
              name + ": the colour image is 10x10, the depth image 64x48");
    cv::imwrite((folder / "eight.png").string(), cv::Mat(48, 64, CV_8U, cv::Scalar(7)));
    EXPECT_EQ(readError(folder, head + "depth = eight.png\n" + kIntrinsics),
              name + ": the depth image must be a 16-bit single-channel PNG, " + (folder / "eight.png").string() +
                  " is 8-bit with 1 channels");
}

}  // namespace
}  // namespace landsite
