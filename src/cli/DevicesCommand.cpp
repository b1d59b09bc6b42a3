// landsite devices: what cameras this machine can see, through libusb and V4L2, and what to do
// when one cannot be opened. Finding nothing is an answer, not an error.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "Commands.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/capture/UsbDevices.h"

namespace landsite::cli {
namespace {

void listUsb() {
    std::vector<UsbDeviceInfo> devices;
    try {
        devices = listUsbDevices();
    } catch (const DeviceError& e) {
        std::printf("USB: %s.\n", e.what());
        return;
    }
    if (devices.empty()) {
        std::printf("USB: libusb sees no devices at all, so no USB stereo camera is connected.\n");
        return;
    }
    const auto cameras = std::count_if(devices.begin(), devices.end(), [](const UsbDeviceInfo& d) { return d.video; });
    std::printf("USB: %zu devices, %ld with a video (UVC) interface:\n", devices.size(), static_cast<long>(cameras));
    for (const UsbDeviceInfo& d : devices) {
        std::printf("  bus %03d device %03d  %s  %-5s  %s%s%s\n", d.bus, d.address, formatUsbId(d.vendor, d.product).c_str(),
                    d.video ? "video" : "", d.manufacturer.c_str(), d.name.empty() ? "" : " ", d.name.c_str());
        // One line a mode, under the device: a webcam offers a dozen or more, too many for one line.
        for (const UsbVideoMode& m : d.modes) std::printf("      %s\n", describeVideoMode(m).c_str());
        if (d.video && !d.accessible)
            std::printf("      no permission to open it: %s\n", udevRuleAdvice(d.vendor, d.product).c_str());
    }
    if (cameras > 0) std::printf("Use one with: landsite capture --source usb:VID:PID --calib FILE\n");
}

void listV4l2() {
    std::vector<std::string> nodes;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/dev", ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("video", 0) == 0) nodes.push_back(entry.path().string());
    }
    std::sort(nodes.begin(), nodes.end());
    if (nodes.empty()) {
        std::printf("V4L2: no /dev/video* devices.\n");
        return;
    }
    std::printf("V4L2:");
    for (const std::string& n : nodes) std::printf(" %s", n.c_str());
    std::printf("\nUse one with: landsite capture --source v4l2:/dev/videoN --calib FILE\n");
}

}  // namespace

void addDevicesCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("devices", "list the USB and V4L2 cameras this machine can see");
    cmd->callback([] {
        listUsb();
        listV4l2();
    });
}

}  // namespace landsite::cli
