#include "landsite/capture/UsbDevices.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include <libusb.h>

#include "landsite/capture/DeviceError.h"

namespace landsite {
namespace {

constexpr std::uint8_t kCsInterface = 0x24;
constexpr std::uint8_t kVsFormatUncompressed = 0x04, kVsFrameUncompressed = 0x05, kVsFormatMjpeg = 0x06,
                       kVsFrameMjpeg = 0x07;
constexpr std::uint8_t kVideoStreamingSubclass = 0x02;
// A frame descriptor up to bFrameIntervalType; the intervals follow it.
constexpr std::size_t kFrameFixedBytes = 26;
// The uncompressed format's GUID is its FourCC followed by these bytes, for the formats UVC names.
constexpr std::uint8_t kGuidSuffix[12] = {0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71};

std::uint16_t get16(const std::uint8_t* at) { return static_cast<std::uint16_t>(at[0] | (at[1] << 8)); }
std::uint32_t get32(const std::uint8_t* at) {
    return static_cast<std::uint32_t>(at[0]) | (static_cast<std::uint32_t>(at[1]) << 8) |
           (static_cast<std::uint32_t>(at[2]) << 16) | (static_cast<std::uint32_t>(at[3]) << 24);
}

std::string uncompressedFormatName(const std::uint8_t* guid) {
    if (std::memcmp(guid + 4, kGuidSuffix, sizeof kGuidSuffix) != 0) return "unknown";
    std::string fourcc;
    for (int k = 0; k < 4; ++k) {
        if (guid[k] < 0x20 || guid[k] > 0x7e) return "unknown";
        fourcc += static_cast<char>(guid[k]);
    }
    while (!fourcc.empty() && fourcc.back() == ' ') fourcc.pop_back();
    // libuvc and V4L2 call YUY2 YUYV, as landsite's own options do.
    return fourcc == "YUY2" ? "YUYV" : fourcc.empty() ? "unknown" : fourcc;
}

std::string fpsText(std::uint32_t interval) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", 1e7 / interval);
    std::string out = text;
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
    return out;
}

struct VideoInterfaces {
    bool video = false;
    std::vector<UsbVideoMode> modes;
};

VideoInterfaces videoInterfaces(libusb_device* device) {
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(device, &config) != 0 &&
        libusb_get_config_descriptor(device, 0, &config) != 0)
        return {};
    VideoInterfaces found;
    for (int i = 0; i < config->bNumInterfaces; ++i)
        for (int a = 0; a < config->interface[i].num_altsetting; ++a) {
            const libusb_interface_descriptor& alt = config->interface[i].altsetting[a];
            if (alt.bInterfaceClass != LIBUSB_CLASS_VIDEO) continue;
            found.video = true;
            if (alt.bInterfaceSubClass != kVideoStreamingSubclass || alt.extra_length <= 0) continue;
            // A stereo camera may stream each view on an interface of its own, with the same modes.
            for (UsbVideoMode& m : parseVideoStreamingModes(alt.extra, static_cast<std::size_t>(alt.extra_length)))
                if (std::find(found.modes.begin(), found.modes.end(), m) == found.modes.end())
                    found.modes.push_back(std::move(m));
        }
    libusb_free_config_descriptor(config);
    return found;
}

std::string stringDescriptor(libusb_device_handle* handle, std::uint8_t index) {
    if (index == 0) return {};
    unsigned char text[256] = {};
    const int n = libusb_get_string_descriptor_ascii(handle, index, text, sizeof text);
    return n > 0 ? std::string(reinterpret_cast<char*>(text), static_cast<std::size_t>(n)) : std::string();
}

}  // namespace

std::vector<UsbDeviceInfo> listUsbDevices() {
    libusb_context* context = nullptr;
    const int status = libusb_init(&context);
    if (status != 0)
        throw DeviceError(std::string("USB is not available on this machine (libusb: ") + libusb_error_name(status) +
                          "), so no camera can be found");
    std::unique_ptr<libusb_context, void (*)(libusb_context*)> guard(context, libusb_exit);
    libusb_device** list = nullptr;
    const ssize_t count = libusb_get_device_list(context, &list);
    if (count < 0)
        throw DeviceError(std::string("cannot list USB devices (libusb: ") + libusb_error_name(static_cast<int>(count)) + ")");
    std::vector<UsbDeviceInfo> devices;
    for (ssize_t k = 0; k < count; ++k) {
        libusb_device_descriptor d{};
        if (libusb_get_device_descriptor(list[k], &d) != 0) continue;
        UsbDeviceInfo info;
        info.vendor = d.idVendor;
        info.product = d.idProduct;
        info.bus = libusb_get_bus_number(list[k]);
        info.address = libusb_get_device_address(list[k]);
        VideoInterfaces video = videoInterfaces(list[k]);
        info.video = video.video;
        info.modes = std::move(video.modes);
        libusb_device_handle* handle = nullptr;
        if (libusb_open(list[k], &handle) == 0) {
            info.accessible = true;
            info.manufacturer = stringDescriptor(handle, d.iManufacturer);
            info.name = stringDescriptor(handle, d.iProduct);
            libusb_close(handle);
        }
        devices.push_back(std::move(info));
    }
    libusb_free_device_list(list, 1);
    // libusb's order is the kernel's enumeration's, which changes from one listing to the next.
    std::sort(devices.begin(), devices.end(), [](const UsbDeviceInfo& a, const UsbDeviceInfo& b) {
        return std::pair(a.bus, a.address) < std::pair(b.bus, b.address);
    });
    return devices;
}

std::vector<UsbVideoMode> parseVideoStreamingModes(const std::uint8_t* bytes, std::size_t length) {
    std::vector<UsbVideoMode> modes;
    if (!bytes) return modes;
    std::string format;               // of the format descriptor the frames that follow belong to
    std::uint8_t frame_subtype = 0;   // the frame descriptors' subtype for that format; 0: none
    for (std::size_t at = 0; at + 2 <= length;) {
        const std::size_t size = bytes[at];
        // A zero length would never move on; one past the end is a truncated descriptor.
        if (size < 2 || size > length - at) break;
        const std::uint8_t* d = bytes + at;
        at += size;
        if (d[1] != kCsInterface || size < 3) continue;
        const std::uint8_t subtype = d[2];
        if (subtype == kVsFormatUncompressed) {
            format = size >= 21 ? uncompressedFormatName(d + 5) : "unknown";
            frame_subtype = kVsFrameUncompressed;
        } else if (subtype == kVsFormatMjpeg) {
            format = "MJPEG";
            frame_subtype = kVsFrameMjpeg;
        } else if (subtype == kVsFrameUncompressed || subtype == kVsFrameMjpeg) {
            if (subtype != frame_subtype || size < kFrameFixedBytes) continue;
            UsbVideoMode mode;
            mode.format = format;
            mode.width = get16(d + 5);
            mode.height = get16(d + 7);
            const std::size_t listed = d[25];
            mode.continuous = listed == 0;
            const std::size_t wanted = mode.continuous ? 3 : listed;
            for (std::size_t k = 0; k < wanted && kFrameFixedBytes + 4 * (k + 1) <= size; ++k)
                mode.intervals.push_back(get32(d + kFrameFixedBytes + 4 * k));
            if (mode.continuous && mode.intervals.size() < 2) mode.intervals.clear();
            modes.push_back(std::move(mode));
        } else if (subtype >= 0x08) {
            // A format landsite does not read (frame-based, DV, stream-based...): its frames are not ours.
            frame_subtype = 0;
        }
    }
    return modes;
}

std::string describeVideoMode(const UsbVideoMode& mode) {
    std::string out = mode.format + " " + std::to_string(mode.width) + "x" + std::to_string(mode.height);
    std::vector<std::uint32_t> shown;
    for (std::uint32_t i : mode.intervals)
        if (i > 0) shown.push_back(i);
    if (mode.continuous && mode.intervals.size() >= 2 && mode.intervals[0] > 0 && mode.intervals[1] > 0) {
        // The shortest interval is the fastest rate.
        const auto [fast, slow] = std::minmax(mode.intervals[0], mode.intervals[1]);
        return out + " " + fpsText(slow) + "-" + fpsText(fast) + " fps";
    }
    if (mode.continuous || shown.empty()) return out;
    out += " ";
    for (std::size_t k = 0; k < shown.size(); ++k) {
        if (k > 0) out += '/';
        out += fpsText(shown[k]);
    }
    return out + " fps";
}

std::string formatUsbId(std::uint16_t vendor, std::uint16_t product) {
    char text[16];
    std::snprintf(text, sizeof text, "%04x:%04x", vendor, product);
    return text;
}

std::pair<std::uint16_t, std::uint16_t> parseUsbId(const std::string& text) {
    auto hex = [&](std::string part) -> std::uint16_t {
        if (part.rfind("0x", 0) == 0 || part.rfind("0X", 0) == 0) part = part.substr(2);
        if (part.empty() || part.size() > 4 || part.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
            throw OptionsError("USB id must be VID:PID in hex, such as 1e10:2002, not '" + text + "'");
        return static_cast<std::uint16_t>(std::stoul(part, nullptr, 16));
    };
    const auto colon = text.find(':');
    if (colon == std::string::npos) throw OptionsError("USB id must be VID:PID in hex, such as 1e10:2002, not '" + text + "'");
    return {hex(text.substr(0, colon)), hex(text.substr(colon + 1))};
}

std::string whyListedCameraIsUnusable(const std::vector<UsbDeviceInfo>& devices, std::uint16_t vendor,
                                      std::uint16_t product) {
    const bool any = vendor == 0 && product == 0;
    const auto it = std::find_if(devices.begin(), devices.end(), [&](const UsbDeviceInfo& d) {
        return any ? d.video : d.vendor == vendor && d.product == product;
    });
    if (it == devices.end()) return "";
    char where[64];
    std::snprintf(where, sizeof where, " (bus %d, device %d) is connected, but ", it->bus, it->address);
    const std::string id = formatUsbId(it->vendor, it->product);
    if (!it->accessible) return id + where + "there is no permission to open it: " + udevRuleAdvice(it->vendor, it->product);
    if (!it->video)
        return id + where + "it has no USB video class interface: landsite streams from UVC cameras (a Bumblebee "
                            "over FireWire needs a UVC bridge)";
    return id + where + "libuvc finds no video streaming interface on it that it can drive";
}

std::string udevRuleAdvice(std::uint16_t vendor, std::uint16_t product) {
    char rule[160];
    std::snprintf(rule, sizeof rule,
                  "SUBSYSTEM==\"usb\", ATTRS{idVendor}==\"%04x\", ATTRS{idProduct}==\"%04x\", MODE=\"0666\"", vendor,
                  product);
    return std::string("put the line '") + rule +
           "' in /etc/udev/rules.d/99-landsite-camera.rules, run 'sudo udevadm control --reload-rules && sudo "
           "udevadm trigger', and plug the camera in again";
}

}  // namespace landsite
