// A UVC side-by-side stereo camera emulated down to its URBs (EmulatedUvcCamera.h), reached
// through the production path: libusb's listing, libuvc's negotiation and streaming in
// UvcFrameSource, and the `landsite` binary itself. The frames are a textured pair with a known,
// constant disparity, so what arrives can be compared pixel for pixel, and the scenes `landsite
// capture` writes have a depth that is known in advance.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "EmulatedUsb.h"
#include "EmulatedUvcCamera.h"
#include "common/CommandRun.h"
#include "common/SkipOrFail.h"
#include "common/Watchdog.h"
#include "common/TempFolder.h"
#include "landsite/capture/DeviceError.h"
#include "landsite/capture/FrameLayout.h"
#include "landsite/capture/UsbDevices.h"
#include "landsite/capture/UvcFrameSource.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/ImageCodec.h"

namespace landsite {
namespace {

using test::EmulatedUsb;
using test::EmulatedUvcCamera;
using test::UvcCameraMode;
using test::UvcCameraSpec;
using test::Watchdog;

constexpr int kDisparity = 16;             // pixels, the same everywhere in the pair
using test::k10Fps;
using test::k30Fps;

UvcCameraSpec stereoCamera() {
    UvcCameraSpec spec;
    spec.modes = {{640, 240, {k30Fps, k10Fps}}, {1280, 480, {k30Fps}}};
    return spec;
}

std::vector<std::uint8_t> stereoPair(int k, const UvcCameraMode& mode) {
    return test::texturedStereoYuyv(k, mode, kDisparity);
}

// What a frame of YUYV bytes is once decoded, by OpenCV alone: the views landsite must give.
std::pair<cv::Mat, cv::Mat> expectedViews(const std::vector<std::uint8_t>& yuyv, const UvcCameraMode& mode) {
    const cv::Mat raw(mode.height, mode.width, CV_8UC2, const_cast<std::uint8_t*>(yuyv.data()));
    cv::Mat bgr;
    cv::cvtColor(raw, bgr, cv::COLOR_YUV2BGR_YUYV);
    const int w = mode.width / 2;
    return {bgr.colRange(0, w).clone(), bgr.colRange(w, mode.width).clone()};
}

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Which frame k (from `from` on, within `within`) a captured frame is; -1: none of them.
int whichFrame(const StereoFrame& got, const UvcCameraMode& mode, int from, int within) {
    for (int k = from; k < from + within; ++k) {
        const auto [left, right] = expectedViews(stereoPair(k, mode), mode);
        if (same(got.left, left) && same(got.right, right)) return k;
    }
    return -1;
}

UvcOptions optionsFor(const UvcCameraSpec& spec) {
    UvcOptions o;
    o.vendor = spec.vendor;
    o.product = spec.product;
    o.timeout_ms = 3000;
    return o;
}


#define SKIP_UNLESS_EMULATED(usb) \
    if (!(usb).active()) LANDSITE_SKIP_OR_FAIL("not run under umockdev-wrapper (apt-get install umockdev)")

TEST(UvcCameraEmulated, TheListingGivesItsIdsPlaceAndNames) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    const std::vector<UsbDeviceInfo> devices = listUsbDevices();
    ASSERT_EQ(devices.size(), 1u);
    EXPECT_EQ(formatUsbId(devices[0].vendor, devices[0].product), "1d6b:0102");
    EXPECT_EQ(devices[0].bus, 1);
    EXPECT_EQ(devices[0].address, 5);
    EXPECT_TRUE(devices[0].video);
    EXPECT_TRUE(devices[0].accessible);
    EXPECT_EQ(devices[0].manufacturer, "landsite");
    EXPECT_EQ(devices[0].name, "Emulated stereo camera");
    EXPECT_TRUE(camera.refusedRequests().empty()) << camera.refusedRequests().front();
}

TEST(UvcCameraEmulated, LandsiteDevicesListsItAsAVideoCameraWithItsName) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    EmulatedUvcCamera camera(usb.testbed(), stereoCamera(), stereoPair);
    const test::CommandRun devices = test::landsite("devices", 60);
    EXPECT_EQ(devices.status, 0) << devices.out;
    EXPECT_NE(devices.out.find("USB: 1 devices, 1 with a video (UVC) interface"), std::string::npos) << devices.out;
    EXPECT_NE(devices.out.find("bus 001 device 005  1d6b:0102  video  landsite Emulated stereo camera"),
              std::string::npos)
        << devices.out;
    EXPECT_EQ(devices.out.find("no permission"), std::string::npos) << devices.out;
}

// The modes come from the configuration descriptor libusb reads from sysfs, as the camera's
// frame descriptors give them: a YUYV camera's two sizes and an MJPEG camera's one, each with
// the rates it lists in its order.
TEST(UvcCameraEmulated, TheListingAndLandsiteDevicesGiveTheModesAsTheCamerasOfferThem) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec yuyv = stereoCamera();
    UvcCameraSpec mjpeg = stereoCamera();
    mjpeg.product = 0x0103;
    mjpeg.address = 6;
    mjpeg.product_name = "Emulated MJPEG stereo camera";
    mjpeg.format = test::UvcPayloadFormat::Mjpeg;
    mjpeg.modes = {{2560, 960, {666666, 333333, 2000000}}};
    EmulatedUvcCamera yuyv_camera(usb.testbed(), yuyv, stereoPair);
    EmulatedUvcCamera mjpeg_camera(usb.testbed(), mjpeg, [](int, const UvcCameraMode&) { return std::vector<std::uint8_t>(); });
    const std::vector<UsbDeviceInfo> devices = listUsbDevices();
    ASSERT_EQ(devices.size(), 2u);
    ASSERT_EQ(devices[0].address, 5) << "listed by bus and address";
    ASSERT_EQ(devices[0].modes.size(), 2u);
    EXPECT_EQ(devices[0].modes[0], (UsbVideoMode{"YUYV", 640, 240, {k30Fps, k10Fps}, false}));
    EXPECT_EQ(devices[0].modes[1], (UsbVideoMode{"YUYV", 1280, 480, {k30Fps}, false}));
    ASSERT_EQ(devices[1].modes.size(), 1u);
    EXPECT_EQ(devices[1].modes[0], (UsbVideoMode{"MJPEG", 2560, 960, {666666, 333333, 2000000}, false}));

    const test::CommandRun run = test::landsite("devices", 60);
    EXPECT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("USB: 2 devices, 2 with a video (UVC) interface:\n"
                           "  bus 001 device 005  1d6b:0102  video  landsite Emulated stereo camera\n"
                           "      YUYV 640x240 30/10 fps\n"
                           "      YUYV 1280x480 30 fps\n"
                           "  bus 001 device 006  1d6b:0103  video  landsite Emulated MJPEG stereo camera\n"
                           "      MJPEG 2560x960 15/30/5 fps\n"),
              std::string::npos)
        << run.out;
    EXPECT_TRUE(yuyv_camera.refusedRequests().empty()) << yuyv_camera.refusedRequests().front();
}

TEST(UvcCameraEmulated, CaptureNegotiatesTheDefaultModeAndGivesTheFramesSentPixelForPixel) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    UvcFrameSource source(optionsFor(spec));
    EXPECT_EQ(source.describe(), "usb 1d6b:0102 (landsite Emulated stereo camera), sbs layout");
    const test::UvcNegotiation committed = camera.commit();
    EXPECT_EQ(committed.format, 1);
    EXPECT_EQ(committed.frame, 1) << "the default frame descriptor";
    EXPECT_EQ(committed.interval, k30Fps) << "the first interval it offers";
    int last = -1;
    for (int n = 0; n < 5; ++n) {
        const std::optional<StereoFrame> frame = source.next();
        ASSERT_TRUE(frame);
        ASSERT_EQ(frame->left.size(), cv::Size(320, 240));
        ASSERT_EQ(frame->right.size(), cv::Size(320, 240));
        // Frames the program did not ask for in time are dropped (libuvc keeps the newest), but
        // each one given is one sent, whole, and they come in order.
        const int k = whichFrame(*frame, spec.modes[0], last + 1, camera.framesSent() - last + 1);
        ASSERT_GE(k, 0) << "frame " << n << " is none of the frames sent after frame " << last;
        last = k;
        EXPECT_EQ(frame->name, "frame " + std::to_string(n + 1));
    }
    EXPECT_TRUE(camera.refusedRequests().empty()) << camera.refusedRequests().front();
}

TEST(UvcCameraEmulated, TheSizeAndRateAskedForAreTheOnesCommitted) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    UvcOptions o = optionsFor(spec);
    o.width = 1280;
    o.height = 480;
    {
        UvcFrameSource big(o);
        EXPECT_EQ(camera.commit().frame, 2);
        const std::optional<StereoFrame> frame = big.next();
        ASSERT_TRUE(frame);
        EXPECT_GE(whichFrame(*frame, spec.modes[1], 0, camera.framesSent() + 1), 0);
    }
    o.width = 640;
    o.height = 240;
    o.fps = 10;
    UvcFrameSource slow(o);
    EXPECT_EQ(camera.commit().frame, 1);
    EXPECT_EQ(camera.commit().interval, k10Fps);
    EXPECT_EQ(camera.probe().interval, k10Fps) << "probed before it was committed";
    ASSERT_TRUE(slow.next());
    // A size the camera does not have is refused before any frame, naming it.
    o.width = 800;
    o.height = 600;
    o.fps = 0;
    try {
        UvcFrameSource none(o);
        FAIL() << "opened at a size the camera does not have";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("1d6b:0102 offers no 800x600 format"), std::string::npos) << e.what();
    }
}

TEST(UvcCameraEmulated, ACameraThatStopsSendingIsReportedWhenTheTimeoutPasses) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, [](int k, const UvcCameraMode& mode) {
        return k < 2 ? stereoPair(k, mode) : std::vector<std::uint8_t>();
    });
    UvcOptions o = optionsFor(spec);
    o.timeout_ms = 500;
    // libuvc 0.0.6 deadlocked on the wait after a timed-out one: should that come back, this
    // test ends with the reason instead of hanging until ctest gives up.
    const Watchdog watchdog("UvcFrameSource hung on a camera that stopped sending (libuvc's deadlock?)");
    UvcFrameSource source(o);
    ASSERT_TRUE(source.next());
    try {
        // The second frame may be the last one sent or already past; the one after never comes.
        source.next();
        source.next();
        FAIL() << "a frame from a camera that sent only two";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("no frame from the camera 1d6b:0102 in 500 ms"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(camera.framesSent(), 2);
}

TEST(UvcCameraEmulated, LandsiteCaptureFromACameraThatStopsSendingEndsWithTheReason) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    EmulatedUvcCamera camera(usb.testbed(), stereoCamera(), [](int k, const UvcCameraMode& mode) {
        return k < 2 ? stereoPair(k, mode) : std::vector<std::uint8_t>();
    });
    test::TempFolder folder;
    {
        std::ofstream calib(folder / "calib.txt");
        calib << "cam0=[400 0 160; 0 400 120; 0 0 1]\ncam1=[400 0 160; 0 400 120; 0 0 1]\n"
                 "baseline=100\nwidth=320\nheight=240\n";
    }
    const test::CommandRun run = test::landsite(
        "capture --source usb:1d6b:0102 --frames 5 --calib " + (folder / "calib.txt").string(), 60);
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_NE(run.out.find("capture stopped after "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("frames: no frame from the camera 1d6b:0102 in 2000 ms"), std::string::npos) << run.out;
    EXPECT_EQ(camera.framesSent(), 2);
}

TEST(UvcCameraEmulated, ACameraUnpluggedWhileStreamingIsReportedAsUnplugged) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    const Watchdog watchdog("UvcFrameSource hung on a camera unplugged while streaming");
    UvcFrameSource source(optionsFor(spec));
    ASSERT_TRUE(source.next());
    camera.unplug();
    try {
        // A frame libuvc already holds may still come; none after the next transfer's failure.
        for (int n = 0; n < 3; ++n) source.next();
        FAIL() << "frames from an unplugged camera";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("the camera 1d6b:0102 was unplugged while streaming"), std::string::npos)
            << e.what();
    }
}

// The production path end to end: `landsite capture --source usb:VID:PID` in a process of its
// own, against the camera this process answers for, writes one scene a frame, at the depth the
// disparity sent means: z = f * baseline / d.
TEST(UvcCameraEmulated, LandsiteCaptureWritesAFrameAsASceneAtTheDepthSent) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    test::TempFolder folder;
    constexpr double focal = 400, baseline_m = 0.1;
    {
        std::ofstream calib(folder / "calib.txt");
        calib << "cam0=[400 0 160; 0 400 120; 0 0 1]\ncam1=[400 0 160; 0 400 120; 0 0 1]\n"
                 "doffs=0\nbaseline=100\nwidth=320\nheight=240\nndisp=64\n";
    }
    const test::CommandRun run = test::landsite("capture --source usb:1d6b:0102 --frames 3 --calib " +
                                                    (folder / "calib.txt").string() + " -o " +
                                                    (folder / "scenes").string(),
                                                120);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_NE(run.out.find("source: usb 1d6b:0102 (landsite Emulated stereo camera), sbs layout"), std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("3 frames in"), std::string::npos) << run.out;
    std::vector<std::filesystem::path> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(folder / "scenes")) scenes.push_back(entry.path());
    ASSERT_EQ(scenes.size(), 3u) << run.out;
    const double expected_z = focal * baseline_m / kDisparity;
    for (const auto& path : scenes) {
        const Scene scene = readDataSet(path);
        EXPECT_EQ(scene.width(), 320);
        EXPECT_EQ(scene.height(), 240);
        ASSERT_GT(scene.points.size(), 320u * 240u / 2) << path << ": most of a textured pair matches";
        std::vector<float> z;
        for (const Point& p : scene.points) z.push_back(p.z);
        std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
        EXPECT_NEAR(z[z.size() / 2], expected_z, expected_z * 0.02) << path;
        const auto near = std::count_if(scene.points.begin(), scene.points.end(),
                                        [&](const Point& p) { return std::abs(p.z - expected_z) < expected_z * 0.05; });
        EXPECT_GT(near, static_cast<long>(scene.points.size() * 9 / 10)) << path;
    }
    EXPECT_GE(camera.framesSent(), 3);
}

// An MJPEG camera: frames of their own lengths, each JPEG over several payloads. What arrives is
// the JPEG sent, decoded: as landsite's decoder makes it of the bytes sent, and close to the
// picture before compression.
TEST(UvcCameraEmulated, AnMjpegCameraGivesTheJpegsSentDecoded) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.format = test::UvcPayloadFormat::Mjpeg;
    spec.payload_bytes = 16384;
    auto picture = [](int k, const UvcCameraMode& mode) {
        cv::Mat small(mode.height / 8, mode.width / 8, CV_8UC3), bgr;
        cv::RNG rng(0x3e9 + static_cast<std::uint64_t>(k));
        rng.fill(small, cv::RNG::UNIFORM, 0, 256);
        cv::resize(small, bgr, cv::Size(mode.width, mode.height), 0, 0, cv::INTER_CUBIC);
        return bgr;
    };
    auto jpeg = [&](int k, const UvcCameraMode& mode) {
        std::vector<std::uint8_t> bytes;
        cv::imencode(".jpg", picture(k, mode), bytes, {cv::IMWRITE_JPEG_QUALITY, 95});
        return bytes;
    };
    const UvcCameraMode& mode = spec.modes[0];
    ASSERT_GT(jpeg(0, mode).size(), 2 * spec.payload_bytes) << "a JPEG that fits one payload tests less";
    EmulatedUvcCamera camera(usb.testbed(), spec, jpeg);
    UvcFrameSource source(optionsFor(spec));
    EXPECT_EQ(camera.commit().frame, 1);
    int last = -1;
    for (int n = 0; n < 3; ++n) {
        const std::optional<StereoFrame> frame = source.next();
        ASSERT_TRUE(frame);
        int found = -1;
        for (int k = last + 1; k <= camera.framesSent() + 1 && found < 0; ++k) {
            const std::vector<std::uint8_t> bytes = jpeg(k, mode);
            const DecodedImage decoded = decodeImage(bytes.data(), bytes.size(), "frame");
            cv::Mat bgr;
            cv::cvtColor(cv::Mat(decoded.height, decoded.width, CV_8UC3, const_cast<std::uint8_t*>(decoded.bytes.data())),
                         bgr, cv::COLOR_RGB2BGR);
            if (same(frame->left, bgr.colRange(0, mode.width / 2).clone()) &&
                same(frame->right, bgr.colRange(mode.width / 2, mode.width).clone()))
                found = k;
        }
        ASSERT_GE(found, 0) << "frame " << n << " is none of the JPEGs sent after JPEG " << last;
        last = found;
        const cv::Mat sent = picture(found, mode);
        const double mean_error = cv::norm(frame->left, sent.colRange(0, mode.width / 2), cv::NORM_L1) /
                                  (frame->left.total() * 3);
        EXPECT_LT(mean_error, 3.0) << "grey levels from the picture before compression";
    }
}

// A Point Grey camera behind a UVC bridge, as landsite reaches a Bumblebee: both 8-bit views in
// one 16-bit pixel (byte 0 the right camera's, byte 1 the left's), carried as YUYV.
TEST(UvcCameraEmulated, ABumblebeeStyleInterleavedCameraGivesBothViewsBackByteForByte) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec;
    spec.vendor = 0x1e10;
    spec.product = 0x2002;
    spec.manufacturer = "Point Grey Research";
    spec.product_name = "Bumblebee2 BB2-08S2";
    spec.modes = {{320, 240, {k30Fps}}};
    auto views = [](int k) {
        cv::Mat left(240, 320, CV_8U), right(240, 320, CV_8U);
        cv::RNG rng(0xb00 + static_cast<std::uint64_t>(k));
        rng.fill(left, cv::RNG::UNIFORM, 0, 256);
        rng.fill(right, cv::RNG::UNIFORM, 0, 256);
        return std::pair{left, right};
    };
    EmulatedUvcCamera camera(usb.testbed(), spec, [&](int k, const UvcCameraMode&) {
        const auto [left, right] = views(k);
        std::vector<std::uint8_t> bytes;
        for (int r = 0; r < 240; ++r)
            for (int c = 0; c < 320; ++c) {
                bytes.push_back(right.at<std::uint8_t>(r, c));
                bytes.push_back(left.at<std::uint8_t>(r, c));
            }
        return bytes;
    });
    UvcOptions o = optionsFor(spec);
    o.format.layout = FrameLayout::Interleaved16;
    UvcFrameSource source(o);
    EXPECT_EQ(source.describe(), "usb 1e10:2002 (Point Grey Research Bumblebee2 BB2-08S2), interleaved16 layout");
    int last = -1;
    for (int n = 0; n < 3; ++n) {
        const std::optional<StereoFrame> frame = source.next();
        ASSERT_TRUE(frame);
        int found = -1;
        for (int k = last + 1; k <= camera.framesSent() + 1 && found < 0; ++k) {
            const auto [left, right] = views(k);
            if (same(frame->left, left) && same(frame->right, right)) found = k;
        }
        ASSERT_GE(found, 0) << "frame " << n << " is none of the pairs sent after pair " << last;
        last = found;
    }
}

// Issue 11 item 2: a camera that misbehaves. Each frame given is one sent, whole and of the
// mode's size; a frame that cannot be is dropped, and when none comes capture stops with a
// one-line reason; never a crash or a hang.

// Frames given from `source`, each checked to be a frame sent (after the last one given) at the
// mode's size; the k of each.
std::vector<int> framesGiven(UvcFrameSource& source, EmulatedUvcCamera& camera, const UvcCameraMode& mode, int count) {
    std::vector<int> ks;
    int last = -1;
    for (int n = 0; n < count; ++n) {
        const std::optional<StereoFrame> frame = source.next();
        if (!frame) {
            ADD_FAILURE() << "the stream ended after " << n << " frames";
            break;
        }
        EXPECT_EQ(frame->left.size(), cv::Size(mode.width / 2, mode.height));
        EXPECT_EQ(frame->right.size(), cv::Size(mode.width / 2, mode.height));
        const int k = whichFrame(*frame, mode, last + 1, camera.framesSent() - last + 1);
        if (k < 0) {
            ADD_FAILURE() << "frame " << n << " is none of the frames sent after frame " << last;
            break;
        }
        ks.push_back(k);
        last = k;
    }
    return ks;
}

TEST(UvcCameraFaults, TransfersThatStallAFewTimesAreRetriedAndTheFramesComeWhole) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.payload_bytes = 16384;  // a frame in 19 payloads: the stalls fall inside frames
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    const Watchdog watchdog("UvcFrameSource hung on a camera whose endpoint stalled");
    UvcFrameSource source(optionsFor(spec));
    ASSERT_TRUE(source.next());
    camera.stallStreaming(7);
    EXPECT_EQ(framesGiven(source, camera, spec.modes[0], 4).size(), 4u);
    EXPECT_EQ(camera.stalledTransfers(), 7);
}

TEST(UvcCameraFaults, AnEndpointThatStaysHaltedStopsCaptureWithTheReason) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    UvcOptions o = optionsFor(spec);
    o.timeout_ms = 500;
    const Watchdog watchdog("UvcFrameSource hung on a camera whose endpoint stays halted");
    UvcFrameSource source(o);
    ASSERT_TRUE(source.next());
    camera.stallStreaming(EmulatedUvcCamera::kUntilCleared);
    try {
        for (int n = 0; n < 3; ++n) source.next();  // what libuvc holds already may still come
        FAIL() << "frames from a halted endpoint";
    } catch (const DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no frame from the camera 1d6b:0102 in 500 ms"), std::string::npos) << what;
        EXPECT_NE(what.find("its video endpoint 0x81 is halted"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_GT(camera.stalledTransfers(), 0);
}

TEST(UvcCameraFaults, AFrameShorterThanTheModeIsDroppedAndCaptureGoesOn) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, [](int k, const UvcCameraMode& mode) {
        std::vector<std::uint8_t> bytes = stereoPair(k, mode);
        if (k == 2 || k == 3) bytes.resize(bytes.size() / 2);  // EOF half way
        return bytes;
    });
    const Watchdog watchdog("UvcFrameSource hung on a short frame");
    UvcFrameSource source(optionsFor(spec));
    const std::vector<int> ks = framesGiven(source, camera, spec.modes[0], 4);
    ASSERT_EQ(ks.size(), 4u);
    EXPECT_EQ(std::count_if(ks.begin(), ks.end(), [](int k) { return k == 2 || k == 3; }), 0);
    EXPECT_GE(ks.back(), 4);
}

TEST(UvcCameraFaults, ACameraSendingOnlyShortFramesIsReportedInOneLine) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    const UvcCameraSpec spec = stereoCamera();
    EmulatedUvcCamera camera(usb.testbed(), spec, [](int k, const UvcCameraMode& mode) {
        std::vector<std::uint8_t> bytes = stereoPair(k, mode);
        bytes.resize(bytes.size() - 640);
        return bytes;
    });
    UvcOptions o = optionsFor(spec);
    o.timeout_ms = 300;
    const Watchdog watchdog("UvcFrameSource hung on a camera of short frames");
    UvcFrameSource source(o);
    try {
        source.next();
        FAIL() << "a frame from a camera whose frames are all short";
    } catch (const DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no whole frame from the camera 1d6b:0102 in 300 ms, only torn ones: YUYV frame 640x240 "
                            "is short: 306560 of 307200 bytes"),
                  std::string::npos)
            << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_GT(camera.framesSent(), 2);
}

// `landsite capture` in a process of its own: a camera of short frames stops it with the reason,
// status 1, no scene written.
TEST(UvcCameraFaults, LandsiteCaptureFromACameraOfShortFramesEndsWithTheReason) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    EmulatedUvcCamera camera(usb.testbed(), stereoCamera(), [](int k, const UvcCameraMode& mode) {
        std::vector<std::uint8_t> bytes = stereoPair(k, mode);
        bytes.resize(bytes.size() / 4);
        return bytes;
    });
    test::TempFolder folder;
    {
        std::ofstream calib(folder / "calib.txt");
        calib << "cam0=[400 0 160; 0 400 120; 0 0 1]\ncam1=[400 0 160; 0 400 120; 0 0 1]\n"
                 "baseline=100\nwidth=320\nheight=240\n";
    }
    const test::CommandRun run = test::landsite("capture --source usb:1d6b:0102 --frames 3 --calib " +
                                                    (folder / "calib.txt").string() + " -o " + (folder / "scenes").string(),
                                                60);
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_NE(run.out.find("capture stopped after 0 frames: no whole frame from the camera 1d6b:0102 in 2000 ms, only "
                           "torn ones: YUYV frame 640x240 is short: 76800 of 307200 bytes\n"),
              std::string::npos)
        << run.out;
    EXPECT_FALSE(std::filesystem::exists(folder / "scenes") && !std::filesystem::is_empty(folder / "scenes")) << run.out;
    EXPECT_GT(camera.framesSent(), 10);
}

// Payload headers that lie about their length: longer than the payload (libuvc drops the payload,
// so its frame is short), and 0 (libuvc takes the header for pixels, so its frame is 12 bytes
// long and shifted). Neither frame may be given; the ones around them are.
TEST(UvcCameraFaults, AFrameWithAPayloadHeaderOfTheWrongLengthIsDropped) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.payload_bytes = 16384;
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    camera.setPayloadEditor([](int k, int payload, std::uint8_t* bytes, int&) {
        if (k == 2 && payload == 3) bytes[0] = 255;
        if (k == 4 && payload == 5) bytes[0] = 0;
    });
    const Watchdog watchdog("UvcFrameSource hung on a payload header of the wrong length");
    UvcFrameSource source(optionsFor(spec));
    const std::vector<int> ks = framesGiven(source, camera, spec.modes[0], 6);
    ASSERT_EQ(ks.size(), 6u);
    EXPECT_EQ(std::count_if(ks.begin(), ks.end(), [](int k) { return k == 2 || k == 4; }), 0);
}

// A payload cut short on the wire (fewer bytes than its header and the frame promise) and one
// with the header's error bit: the frame they belong to is short and dropped.
TEST(UvcCameraFaults, AFrameWithACutOrFailedPayloadIsDropped) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.payload_bytes = 16384;
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    camera.setPayloadEditor([](int k, int payload, std::uint8_t* bytes, int& length) {
        if (k == 1 && payload == 2) length = 100;
        if (k == 3 && payload == 0) bytes[1] |= 0x40;  // UVC's error bit
    });
    const Watchdog watchdog("UvcFrameSource hung on a cut payload");
    UvcFrameSource source(optionsFor(spec));
    const std::vector<int> ks = framesGiven(source, camera, spec.modes[0], 5);
    ASSERT_EQ(ks.size(), 5u);
    EXPECT_EQ(std::count_if(ks.begin(), ks.end(), [](int k) { return k == 1 || k == 3; }), 0);
}

// A camera that STALLs the commit: refused before any frame, in one line.
TEST(UvcCameraFaults, ACameraThatRefusesTheCommitIsReportedBeforeAnyFrame) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.stalled_controls = {{2, 0x01}};  // SET_CUR of the commit control
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    try {
        UvcFrameSource source(optionsFor(spec));
        FAIL() << "streaming from a camera that refused the commit";
    } catch (const DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the camera 1d6b:0102 does not start streaming"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_EQ(camera.framesSent(), 0);
    EXPECT_EQ(camera.commit().frame, 0);
}

// A camera that STALLs every probe request: libuvc 0.0.6 does not look at the probe's errors,
// and would commit its own guess and stream in transfers of no bytes until the timeout.
TEST(UvcCameraFaults, ACameraThatRefusesTheProbeIsReportedBeforeAnyFrame) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.stalled_controls = {{1, 0x01}, {1, 0x81}, {1, 0x82}, {1, 0x83}, {1, 0x87}};
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    const Watchdog watchdog("UvcFrameSource hung on a camera that refused the probe");
    try {
        UvcFrameSource source(optionsFor(spec));
        FAIL() << "streaming from a camera that refused the probe";
    } catch (const DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the camera 1d6b:0102 does not answer the probe of its format"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_EQ(camera.commit().frame, 0) << "refused before the commit";
    EXPECT_FALSE(camera.refusedRequests().empty());
}

// A camera whose probe answers another mode than the one set (it picks its own): the stream is
// at the size asked for, or the camera is refused naming both sizes; never frames of a size
// nobody asked for.
TEST(UvcCameraFaults, ACameraThatAnswersTheProbeWithAnotherModeIsRefused) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.probe_answer_frame = 1;  // 640x240, whatever is asked
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    UvcOptions o = optionsFor(spec);
    o.width = 1280;
    o.height = 480;
    try {
        UvcFrameSource source(o);
        FAIL() << "streaming " << camera.commit().frame << " from a camera that answered 640x240 for 1280x480";
    } catch (const DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the camera 1d6b:0102 answered 1280x480 with 640x240"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_EQ(camera.framesSent(), 0);
}

// A camera whose probe names a format it does not have (bFormatIndex 2 of its one): refused before
// any frame, whether a size was asked for or not, never frames decoded as a format it lacks.
TEST(UvcCameraFaults, ACameraThatAnswersTheProbeWithAFormatItLacksIsRefused) {
    EmulatedUsb usb;
    SKIP_UNLESS_EMULATED(usb);
    UvcCameraSpec spec = stereoCamera();
    spec.probe_answer_format = 2;
    EmulatedUvcCamera camera(usb.testbed(), spec, stereoPair);
    UvcOptions sized = optionsFor(spec);
    sized.width = 640;
    sized.height = 240;
    for (const UvcOptions& o : {optionsFor(spec), sized}) {
        try {
            UvcFrameSource source(o);
            FAIL() << "streaming from a camera whose probe named format 2 of 1 (size asked: " << o.width << ")";
        } catch (const DeviceError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("the camera 1d6b:0102 ", 0), 0u) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            if (o.width > 0) {
                EXPECT_NE(what.find("answered 640x240 with a mode it does not list"), std::string::npos) << what;
            } else {
                EXPECT_NE(what.find("does not start streaming"), std::string::npos) << what;
            }
        }
    }
    EXPECT_EQ(camera.framesSent(), 0);
}

}  // namespace
}  // namespace landsite
