#include "landsite/capture/UsbDevices.h"

#include <cstdint>
#include <random>
#include <vector>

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
    UsbDeviceInfo locked{0x1e10, 0x2002, 1, 4, true, false, "", "", {}};
    UsbDeviceInfo stick{0x0781, 0x5567, 1, 9, false, true, "", "", {}};
    UsbDeviceInfo webcam{0x046d, 0x0825, 2, 7, true, true, "", "", {}};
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

// VideoStreaming class-specific descriptors as a camera's configuration carries them (UVC 1.1).
using Bytes = std::vector<std::uint8_t>;

void put16(Bytes& out, unsigned v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xff));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put32(Bytes& out, std::uint32_t v) {
    put16(out, v & 0xffff);
    put16(out, v >> 16);
}

Bytes inputHeader(int formats) {
    Bytes d{static_cast<std::uint8_t>(13 + formats), 0x24, 0x01, static_cast<std::uint8_t>(formats)};
    put16(d, 0);  // wTotalLength: not what the parser goes by
    d.insert(d.end(), {0x81, 0, 2, 0, 0, 0, 1});
    for (int k = 0; k < formats; ++k) d.push_back(0);
    return d;
}

Bytes uncompressedFormat(const std::string& fourcc, int frames) {
    Bytes d{27, 0x24, 0x04, 1, static_cast<std::uint8_t>(frames)};
    for (int k = 0; k < 4; ++k) d.push_back(static_cast<std::uint8_t>(fourcc.at(static_cast<std::size_t>(k))));
    d.insert(d.end(), {0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71});
    d.insert(d.end(), {16, 1, 0, 0, 0, 0});
    return d;
}

Bytes mjpegFormat(int frames) { return {11, 0x24, 0x06, 2, static_cast<std::uint8_t>(frames), 1, 1, 0, 0, 0, 0}; }

// intervals: discrete ones, or with `continuous` min, max and step.
Bytes frame(std::uint8_t subtype, int index, int width, int height, const std::vector<std::uint32_t>& intervals,
            bool continuous = false) {
    Bytes d{static_cast<std::uint8_t>(26 + 4 * intervals.size()), 0x24, subtype, static_cast<std::uint8_t>(index), 0};
    put16(d, static_cast<unsigned>(width));
    put16(d, static_cast<unsigned>(height));
    put32(d, 1000000);
    put32(d, 2000000);
    put32(d, static_cast<std::uint32_t>(width * height * 2));
    put32(d, intervals.front());
    d.push_back(static_cast<std::uint8_t>(continuous ? 0 : intervals.size()));
    for (std::uint32_t i : intervals) put32(d, i);
    return d;
}

Bytes join(const std::vector<Bytes>& parts) {
    Bytes out;
    for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

// A stereo camera's streaming interface: YUYV at two sizes, MJPEG at one with a continuous range,
// a still image descriptor and a colour matching descriptor where cameras put them.
Bytes stereoCameraStreaming() {
    const Bytes still{10, 0x24, 0x03, 0, 1, 0x80, 0x02, 0xe0, 0x01, 0};
    const Bytes colour{6, 0x24, 0x0d, 1, 1, 4};
    return join({inputHeader(2), uncompressedFormat("YUY2", 2), frame(0x05, 1, 1280, 480, {333333, 666666}),
                 frame(0x05, 2, 640, 240, {333333, 666666, 1000000}), still, colour, mjpegFormat(1),
                 frame(0x07, 1, 2560, 960, {333333, 2000000, 333333}, true), colour});
}

std::vector<std::string> described(const std::vector<UsbVideoMode>& modes) {
    std::vector<std::string> out;
    for (const UsbVideoMode& m : modes) out.push_back(describeVideoMode(m));
    return out;
}

TEST(UsbVideoModes, EachFrameDescriptorIsAModeOfTheFormatBeforeIt) {
    const Bytes bytes = stereoCameraStreaming();
    const std::vector<UsbVideoMode> modes = parseVideoStreamingModes(bytes.data(), bytes.size());
    EXPECT_EQ(described(modes), (std::vector<std::string>{"YUYV 1280x480 30/15 fps", "YUYV 640x240 30/15/10 fps",
                                                          "MJPEG 2560x960 5-30 fps"}));
    ASSERT_EQ(modes.size(), 3u);
    EXPECT_EQ(modes[1].intervals, (std::vector<std::uint32_t>{333333, 666666, 1000000}));
    EXPECT_FALSE(modes[1].continuous);
    EXPECT_TRUE(modes[2].continuous);
    EXPECT_EQ(modes[2].intervals, (std::vector<std::uint32_t>{333333, 2000000, 333333}));
}

TEST(UsbVideoModes, UncompressedFormatsAreNamedByTheirGuidsFourcc) {
    auto formatOf = [](const Bytes& format) {
        const Bytes bytes = join({format, frame(0x05, 1, 752, 480, {400000})});
        const std::vector<UsbVideoMode> modes = parseVideoStreamingModes(bytes.data(), bytes.size());
        return modes.size() == 1 ? describeVideoMode(modes[0]) : "modes: " + std::to_string(modes.size());
    };
    EXPECT_EQ(formatOf(uncompressedFormat("NV12", 1)), "NV12 752x480 25 fps");
    EXPECT_EQ(formatOf(uncompressedFormat("Y8  ", 1)), "Y8 752x480 25 fps");
    EXPECT_EQ(formatOf(uncompressedFormat("\x01\x02\x03\x04", 1)), "unknown 752x480 25 fps");
    Bytes vendor_guid = uncompressedFormat("YUY2", 1);
    vendor_guid[20] ^= 0xff;  // the GUID's last byte: not UVC's family of GUIDs
    EXPECT_EQ(formatOf(vendor_guid), "unknown 752x480 25 fps");
    // 29.97 fps, as NTSC-rate cameras give it.
    const Bytes ntsc = join({uncompressedFormat("YUY2", 1), frame(0x05, 1, 640, 480, {333667})});
    EXPECT_EQ(described(parseVideoStreamingModes(ntsc.data(), ntsc.size())),
              std::vector<std::string>{"YUYV 640x480 29.97 fps"});
}

TEST(UsbVideoModes, FramesOfAFormatItDoesNotReadOrWithNoFormatAreNotModes) {
    Bytes frame_based{28, 0x24, 0x10, 1, 1};  // H.264 as frame-based (UVC 1.5)
    frame_based.resize(28, 0);
    const Bytes bytes = join({frame(0x05, 1, 320, 240, {333333}),  // before any format
                              mjpegFormat(1), frame(0x05, 1, 640, 480, {333333}),  // an uncompressed frame under MJPEG
                              frame_based, frame(0x07, 1, 1920, 1080, {333333})});
    EXPECT_TRUE(parseVideoStreamingModes(bytes.data(), bytes.size()).empty());
    EXPECT_TRUE(parseVideoStreamingModes(nullptr, 100).empty());
}

// Every prefix of a good interface's descriptors, as a truncated configuration gives it: the modes
// are those whose descriptors are whole, in order, and nothing is read past the end (the parser
// gets a copy of exactly that many bytes, so an address sanitizer or valgrind sees any overread).
TEST(UsbVideoModes, ATruncatedDescriptorEndsTheModesAtTheLastWholeOne) {
    const Bytes bytes = stereoCameraStreaming();
    const std::vector<UsbVideoMode> all = parseVideoStreamingModes(bytes.data(), bytes.size());
    std::size_t previous = 0;
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
        const Bytes cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
        const std::vector<UsbVideoMode> modes = parseVideoStreamingModes(cut.data(), cut.size());
        ASSERT_LE(modes.size(), all.size()) << n;
        ASSERT_GE(modes.size(), previous) << n << " bytes give fewer modes than fewer bytes did";
        for (std::size_t k = 0; k < modes.size(); ++k) ASSERT_EQ(modes[k], all[k]) << n << " bytes, mode " << k;
        previous = modes.size();
    }
    EXPECT_EQ(previous, 3u);
}

TEST(UsbVideoModes, LengthsThatLieAreNeverFollowedOutOfTheDescriptor) {
    // bLength 0 would never move on; 1 is shorter than a descriptor's own header.
    for (std::uint8_t length : {0, 1}) {
        Bytes bytes = stereoCameraStreaming();
        bytes[0] = length;
        EXPECT_TRUE(parseVideoStreamingModes(bytes.data(), bytes.size()).empty()) << int(length);
    }
    // A frame that lists more intervals than its bLength holds gives the ones inside it.
    Bytes frame_bytes = frame(0x05, 1, 640, 480, {333333, 666666});
    frame_bytes[25] = 200;
    const Bytes lying = join({uncompressedFormat("YUY2", 1), frame_bytes, frame(0x05, 2, 320, 240, {1000000})});
    EXPECT_EQ(described(parseVideoStreamingModes(lying.data(), lying.size())),
              (std::vector<std::string>{"YUYV 640x480 30/15 fps", "YUYV 320x240 10 fps"}));
    // Descriptors too short for their kind: a format without its GUID, a frame without its sizes.
    const Bytes short_format{5, 0x24, 0x04, 1, 1};
    const Bytes short_frame{9, 0x24, 0x05, 1, 0, 0x80, 0x02, 0xe0, 0x01};
    const Bytes shorts = join({short_format, frame(0x05, 1, 640, 480, {333333}), short_frame});
    EXPECT_EQ(described(parseVideoStreamingModes(shorts.data(), shorts.size())),
              std::vector<std::string>{"unknown 640x480 30 fps"});
    // A zero interval (no rate to show) and a continuous range without its max.
    Bytes zero = frame(0x07, 1, 640, 480, {0});
    Bytes half_range = frame(0x07, 2, 320, 240, {333333}, true);
    const Bytes odd = join({mjpegFormat(2), zero, half_range});
    EXPECT_EQ(described(parseVideoStreamingModes(odd.data(), odd.size())),
              (std::vector<std::string>{"MJPEG 640x480", "MJPEG 320x240"}));
}

// Random bytes, and good descriptors with random bytes changed: never a read outside the buffer
// (run under valgrind or a sanitizer build to see one), and what comes back describes itself.
TEST(UsbVideoModes, GarbageGivesNoCrashAndOnlyModesItCanDescribe) {
    std::mt19937 random(0x11);
    const Bytes good = stereoCameraStreaming();
    std::size_t modes_seen = 0;
    for (int round = 0; round < 4000; ++round) {
        Bytes bytes;
        if (round % 2 == 0) {
            bytes.resize(random() % 200);
            for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
            // Descriptors that say they are class-specific video ones, for the walk to go deep.
            for (std::size_t k = 1; k < bytes.size(); k += 1 + random() % 40) bytes[k] = 0x24;
        } else {
            bytes = good;
            for (int flips = 1 + static_cast<int>(random() % 4); flips > 0; --flips)
                bytes[random() % bytes.size()] = static_cast<std::uint8_t>(random());
        }
        const std::vector<UsbVideoMode> modes = parseVideoStreamingModes(bytes.data(), bytes.size());
        ASSERT_LE(modes.size(), bytes.size() / 26) << "a mode is a frame descriptor of 26 bytes or more";
        for (const UsbVideoMode& m : modes) {
            ASSERT_LE(m.intervals.size(), 255u);
            ASSERT_FALSE(describeVideoMode(m).empty());
        }
        modes_seen += modes.size();
    }
    EXPECT_GT(modes_seen, 2000u) << "the changed good descriptors mostly still give their modes";
}

}  // namespace
}  // namespace landsite
