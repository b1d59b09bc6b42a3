#pragma once
// What libusb sees on the USB buses, for `landsite devices` and for messages that tell a user how
// to reach a camera.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace landsite {

struct UsbDeviceInfo {
    std::uint16_t vendor = 0, product = 0;
    int bus = 0, address = 0;
    bool video = false;       // has a USB video class (UVC) interface
    bool accessible = false;  // this user may open it (else a udev rule is needed)
    std::string manufacturer, name;  // the device's strings, when it could be opened
};

// Every device on every bus. Throws DeviceError when libusb cannot start (no USB on this machine).
std::vector<UsbDeviceInfo> listUsbDevices();

// "1e10:2002".
std::string formatUsbId(std::uint16_t vendor, std::uint16_t product);
// "1e10:2002" (hex, with or without 0x) -> vendor, product. Throws OptionsError.
std::pair<std::uint16_t, std::uint16_t> parseUsbId(const std::string& text);

// The udev rule that lets every user open the device, and where it goes; for messages.
std::string udevRuleAdvice(std::uint16_t vendor, std::uint16_t product);

// When libuvc finds no camera that `devices` lists: what the listing says of the one asked for
// (vendor and product 0: the first with a video interface), so that capture and devices agree.
// "1e10:2002 (bus 1, device 4) is connected, but ..." no permission (with the udev rule), or no
// video streaming interface libuvc can drive; empty when the listing has no such device.
std::string whyListedCameraIsUnusable(const std::vector<UsbDeviceInfo>& devices, std::uint16_t vendor,
                                      std::uint16_t product);

}  // namespace landsite
