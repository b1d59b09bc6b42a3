#include "landsite/capture/UsbDevices.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include <libusb.h>

#include "landsite/capture/DeviceError.h"

namespace landsite {
namespace {

bool hasVideoInterface(libusb_device* device) {
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(device, &config) != 0 &&
        libusb_get_config_descriptor(device, 0, &config) != 0)
        return false;
    bool video = false;
    for (int i = 0; i < config->bNumInterfaces && !video; ++i)
        for (int a = 0; a < config->interface[i].num_altsetting; ++a)
            if (config->interface[i].altsetting[a].bInterfaceClass == LIBUSB_CLASS_VIDEO) video = true;
    libusb_free_config_descriptor(config);
    return video;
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
        info.video = hasVideoInterface(list[k]);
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
    return devices;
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
