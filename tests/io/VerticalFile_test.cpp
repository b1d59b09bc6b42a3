// The vertical sidecar: scene.ppm's scene.up, one line "x y z".
#include "landsite/io/VerticalFile.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
    std::ofstream(path) << text;
    return path;
}

std::string errorOf(const std::filesystem::path& path) {
    try {
        readVerticalFile(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(VerticalFile, IsTheDataSetsNameWithUp) {
    EXPECT_EQ(verticalFileFor("/data/descent/1797.ppm"), std::filesystem::path("/data/descent/1797.up"));
    EXPECT_EQ(verticalFileFor("scene"), std::filesystem::path("scene.up"));
}

TEST(VerticalFile, ReadsOneLineOfThreeNumbersAndNormalises) {
    const auto path = write("landsite-a.up", "# from the IMU\n\n0, -3, -4   # x y z\n");
    const Eigen::Vector3d up = readVerticalFile(path);
    EXPECT_NEAR(up.x(), 0.0, 1e-12);
    EXPECT_NEAR(up.y(), -0.6, 1e-12);
    EXPECT_NEAR(up.z(), -0.8, 1e-12);
    EXPECT_NEAR(readVerticalFile(write("landsite-b.up", "0 0 -2\r\n")).z(), -1.0, 1e-12);
}

TEST(VerticalFile, BadFilesSayWhereAndWhat) {
    EXPECT_NE(errorOf(write("landsite-c.up", "0 0\n")).find("landsite-c.up:1: expected the vertical"), std::string::npos);
    EXPECT_NE(errorOf(write("landsite-d.up", "#\n0 0 0\n")).find(":2: the vertical has zero length"), std::string::npos);
    EXPECT_NE(errorOf(write("landsite-e.up", "nan 0 1\n")).find("must be finite"), std::string::npos);
    EXPECT_NE(errorOf(write("landsite-f.up", "0 0 1e999\n")).find("landsite-f.up:1"), std::string::npos);
    EXPECT_NE(errorOf(write("landsite-g.up", "up 0 0 1\n")).find("three numbers"), std::string::npos);
    EXPECT_NE(errorOf(write("landsite-h.up", "# nothing\n")).find("holds no vertical"), std::string::npos);
    EXPECT_NE(errorOf(std::filesystem::path(::testing::TempDir()) / "landsite-none.up").find("no vertical file"),
              std::string::npos);
}

}  // namespace
}  // namespace landsite
