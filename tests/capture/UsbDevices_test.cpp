#include "landsite/capture/UsbDevices.h"

#include <gtest/gtest.h>

#include "landsite/capture/DeviceError.h"

namespace landsite {
namespace {

TEST(UsbDevices, IdsReadAndWriteAsHex) {
    EXPECT_EQ(parseUsbId("1e10:2002"), std::make_pair(std::uint16_t{0x1e10}, std::uint16_t{0x2002}));
    EXPECT_EQ(parseUsbId("0x046D:0X0825"), std::make_pair(std::uint16_t{0x046d}, std::uint16_t{0x0825}));
    EXPECT_EQ(formatUsbId(0x1e10, 0x2), "1e10:0002");
    EXPECT_THROW(parseUsbId("1e10"), OptionsError);
    EXPECT_THROW(parseUsbId("12345:1"), OptionsError);
    EXPECT_THROW(parseUsbId("zz:11"), OptionsError);
    EXPECT_THROW(parseUsbId(":11"), OptionsError);
}

TEST(UsbDevices, UdevAdviceNamesTheDevice) {
    const std::string advice = udevRuleAdvice(0x1e10, 0x2002);
    EXPECT_NE(advice.find("ATTRS{idVendor}==\"1e10\""), std::string::npos) << advice;
    EXPECT_NE(advice.find("ATTRS{idProduct}==\"2002\""), std::string::npos) << advice;
    EXPECT_NE(advice.find("/etc/udev/rules.d/"), std::string::npos) << advice;
    EXPECT_NE(advice.find("udevadm"), std::string::npos) << advice;
}

// What capture says of a camera libuvc cannot find, from what the listing says of it: the same
// words as `landsite devices`, never "no camera found" for one that is connected.
TEST(UsbDevices, ACameraTheListingShowsIsNamedWithWhyItCannotBeUsed) {
    UsbDeviceInfo locked{0x1e10, 0x2002, 1, 4, true, false, "", ""};
    UsbDeviceInfo stick{0x0781, 0x5567, 1, 9, false, true, "", ""};
    UsbDeviceInfo webcam{0x046d, 0x0825, 2, 7, true, true, "", ""};
    const std::string no_permission = whyListedCameraIsUnusable({stick, locked}, 0x1e10, 0x2002);
    EXPECT_EQ(no_permission.rfind("1e10:2002 (bus 1, device 4) is connected, but there is no permission to open it: ", 0),
              0u)
        << no_permission;
    EXPECT_NE(no_permission.find("ATTRS{idVendor}==\"1e10\""), std::string::npos) << "the udev rule that fixes it";
    EXPECT_NE(whyListedCameraIsUnusable({stick}, 0x0781, 0x5567).find("no USB video class interface"), std::string::npos);
    EXPECT_NE(whyListedCameraIsUnusable({webcam}, 0x046d, 0x0825).find("no video streaming interface"), std::string::npos);
    // Any camera: the first with a video interface, never the memory stick.
    EXPECT_EQ(whyListedCameraIsUnusable({stick, webcam}, 0, 0).rfind("046d:0825", 0), 0u);
    EXPECT_EQ(whyListedCameraIsUnusable({stick}, 0, 0), "");
    EXPECT_EQ(whyListedCameraIsUnusable({stick, webcam}, 0x1e10, 0x2002), "") << "not connected: nothing to say";
}

}  // namespace
}  // namespace landsite
