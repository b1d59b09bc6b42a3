#include "landsite/io/PosesFile.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <string>
#include <vector>

#include "common/TempFolder.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

using test::TempFolder;

// The message parsePoses throws, or "" when it accepts the text.
std::string parseError(const std::string& text, std::size_t frames) {
    try {
        parsePoses(text, "poses.txt", frames);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(PosesFile, ReadsOnePosePerFrameWithCommentsBlanksAndCommas) {
    const std::string text =
        "# u v: the frame's ground origin in the first frame's ground coordinates, metres\n"
        "0 0\n"
        "\n"
        "  0.10\t0.02  \r\n"
        "0.21, -0.03  # a comma may separate them\n"
        "-1e3 2.5e-1\n";
    const std::vector<Eigen::Vector2d> poses = parsePoses(text, "poses.txt", 4);
    ASSERT_EQ(poses.size(), 4u);
    EXPECT_EQ(poses[0], Eigen::Vector2d(0, 0));
    EXPECT_EQ(poses[1], Eigen::Vector2d(0.10, 0.02));
    EXPECT_EQ(poses[2], Eigen::Vector2d(0.21, -0.03));
    EXPECT_EQ(poses[3], Eigen::Vector2d(-1000, 0.25));
}

TEST(PosesFile, ReadsAFile) {
    TempFolder folder;
    std::ofstream(folder / "poses.txt") << "0 0\n0.5,0.25\n";
    const std::vector<Eigen::Vector2d> poses = readPoses(folder / "poses.txt", 2);
    ASSERT_EQ(poses.size(), 2u);
    EXPECT_EQ(poses[1], Eigen::Vector2d(0.5, 0.25));
}

TEST(PosesFile, RefusesLinesThatAreNotTwoNumbers) {
    EXPECT_EQ(parseError("0 0\n1\n", 2), "poses.txt:2: expected 'u v' in metres");
    EXPECT_EQ(parseError("0 0 0\n", 1), "poses.txt:1: expected 'u v' in metres");
    EXPECT_EQ(parseError("# start\nnorth 3\n", 1), "poses.txt:2: expected 'u v' in metres");
    EXPECT_EQ(parseError("0 0\n1 2m\n", 2), "poses.txt:2: expected 'u v' in metres");
}

TEST(PosesFile, RefusesACountThatDoesNotMatchTheFrames) {
    EXPECT_EQ(parseError("0 0\n0.5 0\n", 3), "poses.txt: 2 poses for 3 data sets");
    EXPECT_EQ(parseError("# nothing\n\n", 1), "poses.txt: 0 poses for 1 data sets");
}

TEST(PosesFile, RefusesOffsetsOverAMillionMetres) {
    // `--poses` once took 1e30 as it stood.
    EXPECT_EQ(parseError("0 0\n1e30 0\n", 2), "poses.txt:2: the pose (1e+30, 0) is over 1e6 m from the first frame's origin");
    EXPECT_NE(parseError("0 -1000001\n", 1).find("over 1e6 m"), std::string::npos);
    // Each number within the bound, their distance beyond it.
    EXPECT_NE(parseError("800000 800000\n", 1).find("poses.txt:1: the pose (800000, 800000)"), std::string::npos);
    EXPECT_EQ(parseError("0 1e6\n", 1), "");
}

TEST(PosesFile, RefusesNumbersThatAreNotFinite) {
    for (const char* line : {"inf 0\n", "0 nan\n", "1e400 0\n", "0 -1e999\n"})
        EXPECT_NE(parseError(line, 1), "") << line;
}

TEST(PosesFile, RefusesWhatIsNotARegularFile) {
    TempFolder folder;
    EXPECT_THROW(readPoses(folder / "missing.txt", 1), InputError);
    EXPECT_THROW(readPoses(folder.path(), 1), InputError);
    ASSERT_EQ(::mkfifo((folder / "fifo").c_str(), 0600), 0);
    EXPECT_THROW(readPoses(folder / "fifo", 1), InputError);  // and does not block on it
}

}  // namespace
}  // namespace landsite
