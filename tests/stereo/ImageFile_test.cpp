#include "landsite/stereo/ImageFile.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

TEST(ImageFile, ReadsColourGreyAndSixteenBit) {
    const fs::path dir = fs::temp_directory_path() / ("landsite-imagefile-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    cv::Mat grey(4, 6, CV_8U, cv::Scalar(9)), colour(4, 6, CV_8UC3, cv::Scalar(1, 2, 3)), wide(4, 6, CV_16U, cv::Scalar(40000));
    cv::imwrite((dir / "g.png").string(), grey);
    cv::imwrite((dir / "c.png").string(), colour);
    cv::imwrite((dir / "w.png").string(), wide);
    EXPECT_EQ(readImageFile(dir / "g.png").type(), CV_8UC1);
    EXPECT_EQ(readImageFile(dir / "c.png").type(), CV_8UC3);
    EXPECT_EQ(readImageFile(dir / "c.png").at<cv::Vec3b>(1, 1), cv::Vec3b(1, 2, 3));
    EXPECT_EQ(readImageFile(dir / "w.png").at<std::uint16_t>(0, 0), 40000);
    EXPECT_EQ(readGreyImageFile(dir / "c.png").type(), CV_8UC1);
    fs::remove_all(dir);
}

TEST(ImageFile, MissingFoldersAndJunkAreInputErrors) {
    const fs::path dir = fs::temp_directory_path() / ("landsite-imagefile-bad-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "junk.png") << "this is not a PNG";
    auto messageOf = [](const fs::path& p) {
        try {
            readImageFile(p);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_NE(messageOf(dir / "none.png").find("no such file"), std::string::npos);
    EXPECT_NE(messageOf(dir).find("folder"), std::string::npos);
    EXPECT_NE(messageOf(dir / "junk.png").find("not an image"), std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace landsite
