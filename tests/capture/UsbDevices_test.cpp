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

}  // namespace
}  // namespace landsite
