#include "landsite/app/Screenshot.h"

#include <ctime>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "TestScene.h"
#include "landsite/core/Error.h"

namespace landsite::app {
namespace {

TEST(Screenshot, TheNameIsTheLocalTimeAndNeverAnExistingFile) {
    test::TempFolder folder;
    std::tm when{};
    when.tm_year = 2024 - 1900;
    when.tm_mon = 0;
    when.tm_mday = 31;
    when.tm_hour = 14;
    when.tm_min = 25;
    when.tm_sec = 1;
    when.tm_isdst = -1;
    const auto t = std::chrono::system_clock::from_time_t(std::mktime(&when));
    const auto first = screenshotPath(folder.path(), t);
    EXPECT_EQ(first, folder / "landsite-20240131-142501.png");
    std::ofstream(first).put('x');
    const auto second = screenshotPath(folder.path(), t);
    EXPECT_EQ(second, folder / "landsite-20240131-142501-2.png");
    std::ofstream(second).put('x');
    EXPECT_EQ(screenshotPath(folder.path(), t), folder / "landsite-20240131-142501-3.png");
}

TEST(Screenshot, WritesThePixelsAsPngAndRefusesToOverwrite) {
    test::TempFolder folder;
    const int w = 3, h = 2;
    const std::vector<std::uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255,
                                           10, 20, 30, 40, 50, 60, 70, 80, 90};
    const auto path = folder / "shot.png";
    writeScreenshot(rgb, w, h, path);
    const cv::Mat read = cv::imread(path.string(), cv::IMREAD_COLOR);
    ASSERT_EQ(read.cols, w);
    ASSERT_EQ(read.rows, h);
    const cv::Vec3b top_left = read.at<cv::Vec3b>(0, 0);  // OpenCV's BGR
    EXPECT_EQ(top_left, cv::Vec3b(0, 0, 255));
    EXPECT_EQ(read.at<cv::Vec3b>(1, 2), cv::Vec3b(90, 80, 70));
    EXPECT_THROW(writeScreenshot(rgb, w, h, path), InputError);
    EXPECT_THROW(writeScreenshot(rgb, w, h + 1, folder / "wrong.png"), InputError);
    EXPECT_FALSE(std::filesystem::exists(folder / "wrong.png"));
}

TEST(Screenshot, GlsBottomFirstRowsAreWrittenTopFirst) {
    test::TempFolder folder;
    // 1 wide, 3 tall as GL reads it: the bottom row (blue) first, the top row (red) last.
    const std::vector<std::uint8_t> rgb = {0, 0, 255, 0, 255, 0, 255, 0, 0};
    const auto path = folder / "gl.png";
    writeScreenshot(rgb, 1, 3, path, RowOrder::BottomFirst);
    const cv::Mat read = cv::imread(path.string(), cv::IMREAD_COLOR);
    ASSERT_EQ(read.rows, 3);
    EXPECT_EQ(read.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255)) << "red on top";
    EXPECT_EQ(read.at<cv::Vec3b>(2, 0), cv::Vec3b(255, 0, 0)) << "blue at the bottom";
}

}  // namespace
}  // namespace landsite::app
