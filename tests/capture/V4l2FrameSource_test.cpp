#include "landsite/capture/V4l2FrameSource.h"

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
    EXPECT_NE(m, "(no DeviceError)");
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
