// `landsite stereo` on a car's real stereo pair (Karlsruhe, ../shared/data): with the default 5 m
// depth limit the road is all beyond it, and the command says so instead of writing an empty data
// set; --allow-empty writes it; a depth limit that reaches the road gives a cloud.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/CommandRun.h"
#include "common/TempFolder.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

const std::filesystem::path kCar = std::filesystem::path(LANDSITE_SOURCE_DIR) / ".." / "shared" / "data" / "karlsruhe";

std::string carPair() {
    return (kCar / "I1_000000.png").string() + " " + (kCar / "I2_000000.png").string() + " --calib " +
           (kCar / "calib.txt").string();
}

TEST(StereoCommand, AnEmptyCloudIsAnErrorNamingTheLikelyCause) {
    if (!std::filesystem::exists(kCar)) GTEST_SKIP() << "no shared data at " << kCar;
    landsite::test::TempFolder folder;
    const std::string out = (folder / "car.ppm").string();
    const CommandRun refused = landsite("stereo " + carPair() + " -o " + out);
    EXPECT_EQ(refused.status, 1) << refused.out;
    EXPECT_NE(refused.out.find("landsite: error: 0 points"), std::string::npos) << refused.out;
    EXPECT_NE(refused.out.find("raise --max-depth"), std::string::npos) << refused.out;
    EXPECT_NE(refused.out.find("--allow-empty"), std::string::npos) << refused.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written";

    const CommandRun allowed = landsite("stereo " + carPair() + " -o " + out + " --allow-empty");
    EXPECT_EQ(allowed.status, 0) << allowed.out;
    EXPECT_TRUE(std::filesystem::exists(out));

    const CommandRun far = landsite("stereo " + carPair() + " -o " + out + " --force --max-depth 60");
    EXPECT_EQ(far.status, 0) << far.out;
    EXPECT_EQ(far.out.find("error"), std::string::npos) << far.out;
}

}  // namespace
