#include "landsite/capture/V4l2FrameSource.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "landsite/capture/DeviceError.h"

namespace landsite {
namespace {

std::string messageOf(const V4l2Options& o) {
    try {
        V4l2FrameSource source(o);
    } catch (const DeviceError& e) {
        return e.what();
    }
    return "(no DeviceError)";
}

TEST(V4l2FrameSource, MissingDevicesAreDeviceErrors) {
    V4l2Options o;
    o.device = "/dev/video-landsite-none";
    EXPECT_NE(messageOf(o).find("no such video device"), std::string::npos) << messageOf(o);
}

TEST(V4l2FrameSource, AFileThatIsNoCameraIsADeviceError) {
    const std::string path = ::testing::TempDir() + "landsite-not-a-camera";
    std::ofstream(path) << "x";
    V4l2Options o;
    o.device = path;
    const std::string m = messageOf(o);
    EXPECT_NE(m.find(path), std::string::npos) << m;
    // The videoio module was found and loaded (from the build tree): it is the camera that failed.
    EXPECT_NE(m.find("cannot be opened as a V4L2 camera"), std::string::npos) << m;
    std::remove(path.c_str());
}

// The module is looked for in $LANDSITE_MODULE_DIR first; one that is not a module is named in the
// error only when nothing else is found, so a bad directory there does not hide the build tree's.
TEST(V4l2FrameSource, TheModuleDirectoryIsLookedInFirst) {
    const std::string dir = ::testing::TempDir() + "landsite-modules";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/liblandsite_v4l2.so") << "not a shared object";
    ::setenv("LANDSITE_MODULE_DIR", dir.c_str(), 1);
    const std::string path = ::testing::TempDir() + "landsite-not-a-camera-2";
    std::ofstream(path) << "x";
    V4l2Options o;
    o.device = path;
    const std::string m = messageOf(o);
    ::unsetenv("LANDSITE_MODULE_DIR");
    EXPECT_NE(m.find("cannot be opened as a V4L2 camera"), std::string::npos) << m;
    std::filesystem::remove_all(dir);
    std::remove(path.c_str());
}

TEST(V4l2FrameSource, OptionsAreChecked) {
    V4l2Options o;
    o.device.clear();
    EXPECT_THROW(o.check(), OptionsError);
    o.device = "/dev/video0";
    o.height = 480;
    EXPECT_THROW(o.check(), OptionsError);
}

}  // namespace
}  // namespace landsite
