#pragma once
// What libusb sees on the USB buses, for `landsite devices` and for messages that tell a user how
// to reach a camera.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace landsite {

// One frame size of one format a UVC camera offers, with the frame rates it lists for it.
struct UsbVideoMode {
    std::string format;  // "YUYV", "MJPEG", "NV12", ...: the GUID's FourCC (YUY2 as YUYV); "unknown" else
    int width = 0, height = 0;
    // Frame intervals in 100 ns units, in the camera's order; a continuous range as min, max, step.
    std::vector<std::uint32_t> intervals;
    bool continuous = false;

    bool operator==(const UsbVideoMode&) const = default;
};

struct UsbDeviceInfo {
    std::uint16_t vendor = 0, product = 0;
    int bus = 0, address = 0;
    bool video = false;       // has a USB video class (UVC) interface
    bool accessible = false;  // this user may open it (else a udev rule is needed)
    std::string manufacturer, name;  // the device's strings, when it could be opened
    std::vector<UsbVideoMode> modes;  // of its video streaming interfaces, in descriptor order (no permission needed)
};

// Every device on every bus, by bus and address. Throws DeviceError when libusb cannot start (no USB on this machine).
std::vector<UsbDeviceInfo> listUsbDevices();

// The modes that UVC VideoStreaming class-specific descriptors (an interface's `extra` bytes as
// libusb gives them) describe: uncompressed formats (0x04) and MJPEG (0x06), each with the frame
// descriptors (0x05, 0x07) that follow it. Never reads outside `bytes`: a truncated descriptor ends
// the walk, one of a kind it does not know is passed over, a frame's intervals are those that fit.
std::vector<UsbVideoMode> parseVideoStreamingModes(const std::uint8_t* bytes, std::size_t length);

// "YUYV 1280x480 30/15 fps", "MJPEG 640x480 5-30 fps" (continuous).
std::string describeVideoMode(const UsbVideoMode& mode);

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
