// The USB listing through real libusb against emulated buses (umockdev): what a machine with no
// camera, and one with a Point Grey camera and a UVC camera beside another device, list.
#include <algorithm>

#include <gtest/gtest.h>

#include "EmulatedUsb.h"
#include "common/CommandRun.h"
#include "common/TempFolder.h"
#include "common/SkipOrFail.h"
#include "landsite/capture/UsbDevices.h"

namespace landsite {
namespace {

using test::EmulatedUsb;

TEST(UsbDevicesEmulated, ABusWithNothingOnItListsNothing) {
    EmulatedUsb usb;
    if (!usb.active()) LANDSITE_SKIP_OR_FAIL("not run under umockdev-wrapper (apt-get install umockdev)");
    EXPECT_TRUE(listUsbDevices().empty());
}

TEST(UsbDevicesEmulated, EachDeviceIsListedWithItsIdsPlaceAndVideoInterface) {
    EmulatedUsb usb;
    if (!usb.active()) LANDSITE_SKIP_OR_FAIL("not run under umockdev-wrapper (apt-get install umockdev)");
    usb.addDevice(0x1e10, 0x2002, 1, 4, 0xff);  // a Point Grey camera: vendor-specific interface
    usb.addDevice(0x046d, 0x0825, 2, 7, 0x0e);  // a UVC webcam
    usb.addDevice(0x0781, 0x5567, 1, 9, 0x08);  // a memory stick
    std::vector<UsbDeviceInfo> devices = listUsbDevices();
    ASSERT_EQ(devices.size(), 3u);
    EXPECT_EQ((std::vector<int>{devices[0].address, devices[1].address, devices[2].address}), (std::vector<int>{4, 9, 7}))
        << "by bus, then address";
    std::sort(devices.begin(), devices.end(), [](const auto& a, const auto& b) { return a.vendor < b.vendor; });
    EXPECT_EQ(formatUsbId(devices[0].vendor, devices[0].product), "046d:0825");
    EXPECT_EQ(devices[0].bus, 2);
    EXPECT_EQ(devices[0].address, 7);
    EXPECT_TRUE(devices[0].video);
    EXPECT_TRUE(devices[0].modes.empty()) << "a video interface with no streaming descriptors offers none";
    EXPECT_EQ(formatUsbId(devices[1].vendor, devices[1].product), "0781:5567");
    EXPECT_FALSE(devices[1].video);
    EXPECT_EQ(formatUsbId(devices[2].vendor, devices[2].product), "1e10:2002");
    EXPECT_EQ(devices[2].bus, 1);
    EXPECT_EQ(devices[2].address, 4);
    EXPECT_FALSE(devices[2].video) << "the Bumblebee speaks its own protocol, not UVC";
}

// The emulated bus reaches the commands run from the test (they inherit umockdev's preload and
// testbed): devices lists the camera, and capture, which cannot open it, says why in the same
// words instead of "no USB camera found".
TEST(UsbDevicesEmulated, DevicesAndCaptureAgreeOnACameraThatCannotBeOpened) {
    EmulatedUsb usb;
    if (!usb.active()) LANDSITE_SKIP_OR_FAIL("not run under umockdev-wrapper (apt-get install umockdev)");
    usb.addDevice(0x1e10, 0x2002, 1, 4, 0x0e);
    const test::CommandRun devices = test::landsite("devices");
    EXPECT_EQ(devices.status, 0) << devices.out;
    EXPECT_NE(devices.out.find("bus 001 device 004  1e10:2002  video"), std::string::npos) << devices.out;
    test::TempFolder folder;
    const test::CommandRun capture =
        test::landsite("capture --source usb:1e10:2002 --frames 1 -o " + folder.path().string());
    EXPECT_EQ(capture.status, 1) << capture.out;
    EXPECT_NE(capture.out.find("1e10:2002 (bus 1, device 4) is connected, but"), std::string::npos) << capture.out;
    EXPECT_EQ(capture.out.find("no USB camera"), std::string::npos) << capture.out;
}

}  // namespace
}  // namespace landsite
