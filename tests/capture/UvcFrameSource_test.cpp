#include "landsite/capture/UvcFrameSource.h"

#include <gtest/gtest.h>

#include "landsite/capture/DeviceError.h"

namespace landsite {
namespace {

TEST(UvcFrameSource, AMissingCameraIsADeviceErrorThatSaysSo) {
    UvcOptions o;
    o.vendor = 0xfffe;  // no such vendor exists
    o.product = 0x0001;
    try {
        UvcFrameSource source(o);
        FAIL() << "opened a camera that does not exist";
    } catch (const DeviceError& e) {
        const std::string m = e.what();
        // Either there is no USB here at all, or there is and the camera is not on it.
        const bool no_usb = m.find("USB is not available") != std::string::npos;
        const bool not_found = m.find("no USB camera fffe:0001 found") != std::string::npos;
        EXPECT_TRUE(no_usb || not_found) << m;
        if (not_found) {
            EXPECT_NE(m.find("landsite devices"), std::string::npos) << m;
        }
    }
}

TEST(UvcFrameSource, OptionsAreChecked) {
    UvcOptions o;
    o.width = 640;  // a width without a height
    EXPECT_THROW(o.check(), OptionsError);
    o = {};
    o.timeout_ms = 5;
    EXPECT_THROW(UvcFrameSource{o}, OptionsError);
}

}  // namespace
}  // namespace landsite
