#pragma once
// USB devices emulated at the kernel's interface (umockdev): sysfs entries with real descriptors,
// which libusb's own Linux back end enumerates as it would a real bus. The tests that use it run
// under umockdev-wrapper (tests/capture/CMakeLists.txt), whose preload redirects /sys and /dev to
// the testbed; the testbed lives as long as the object.
#include <cstdint>
#include <string>
#include <vector>

#include <umockdev.h>

namespace landsite::test {

class EmulatedUsb {
public:
    EmulatedUsb() : testbed_(umockdev_testbed_new()) {}
    ~EmulatedUsb() { g_object_unref(testbed_); }
    EmulatedUsb(const EmulatedUsb&) = delete;
    EmulatedUsb& operator=(const EmulatedUsb&) = delete;

    // False when not run under umockdev-wrapper: libusb then sees the machine's own bus. (Asked of
    // a live testbed: umockdev answers from the environment the testbed sets up.)
    bool active() const { return umockdev_in_mock_environment(); }

    // For devices that answer their ioctls too (EmulatedUvcCamera.h).
    UMockdevTestbed* testbed() const { return testbed_; }

    // A device at bus `bus`, address `address` with one configuration of one interface of class
    // `interface_class` (0x0e: video, 0xff: vendor specific, as the Bumblebee's).
    void addDevice(std::uint16_t vendor, std::uint16_t product, int bus, int address, std::uint8_t interface_class) {
        const std::uint8_t descriptors[] = {
            // device: USB 2.0, class in the interfaces, 64-byte endpoint 0, one configuration
            18, 1, 0x00, 0x02, 0x00, 0x00, 0x00, 64, static_cast<std::uint8_t>(vendor & 0xff),
            static_cast<std::uint8_t>(vendor >> 8), static_cast<std::uint8_t>(product & 0xff),
            static_cast<std::uint8_t>(product >> 8), 0x00, 0x01, 0, 0, 0, 1,
            // configuration 1 of 18 bytes, one interface, bus powered, 500 mA
            9, 2, 18, 0, 1, 1, 0, 0x80, 250,
            // interface 0 with no endpoints
            9, 4, 0, 0, 0, interface_class, 0, 0, 0};
        const std::string name = std::to_string(bus) + "-" + std::to_string(address);
        const std::string busnum = std::to_string(bus), devnum = std::to_string(address);
        char node[64];
        std::snprintf(node, sizeof node, "/dev/bus/usb/%03d/%03d", bus, address);
        char vid[8], pid[8];
        std::snprintf(vid, sizeof vid, "%04x", vendor);
        std::snprintf(pid, sizeof pid, "%04x", product);
        const gchar* attributes[] = {"busnum", busnum.c_str(), "devnum", devnum.c_str(), "idVendor", vid,
                                     "idProduct", pid, "speed", "480", nullptr};
        const gchar* properties[] = {"DEVNAME", node, "DEVTYPE", "usb_device", "BUSNUM", busnum.c_str(),
                                     "DEVNUM", devnum.c_str(), nullptr};
        gchar* path = umockdev_testbed_add_devicev(testbed_, "usb", name.c_str(), nullptr,
                                                   const_cast<gchar**>(attributes), const_cast<gchar**>(properties));
        std::vector<std::uint8_t> bytes(std::begin(descriptors), std::end(descriptors));
        umockdev_testbed_set_attribute_binary(testbed_, path, "descriptors", bytes.data(), bytes.size());
        g_free(path);
    }

private:
    UMockdevTestbed* testbed_;
};

}  // namespace landsite::test
