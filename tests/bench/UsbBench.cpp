// What a frame costs on the USB capture path, against the UVC stereo camera emulated down to its
// URBs (tests/capture/EmulatedUvcCamera.h): umockdev's ioctl socket, libusb, libuvc and the
// decoding in UvcFrameSource. The camera sends as fast as the host hands it transfers, so the
// frames it finishes in the time measured tell the path's cost (docs/performance.md, "USB capture").
//
// umockdev redirects /sys and /dev only for a process its preload library is in, so run it under
// the wrapper, from the build folder:
//   umockdev-wrapper build/tests/bench/landsite_usb_bench --benchmark_counters_tabular=true
// Without the wrapper libusb would see this machine's own buses: it says so and exits with 1.
#include <time.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "EmulatedUsb.h"
#include "EmulatedUvcCamera.h"
#include "landsite/capture/FrameLayout.h"
#include "landsite/capture/RawFrame.h"
#include "landsite/capture/UvcFrameSource.h"

namespace landsite {
namespace {

using test::EmulatedUsb;
using test::EmulatedUvcCamera;
using test::UvcCameraMode;
using test::UvcCameraSpec;

using test::k30Fps;
constexpr int kHeaderBytes = 12;  // the emulated camera's payload header

// A frame's YUYV bytes: a ramp in the luma, neutral chroma. Made once per benchmark, so that the
// cost measured is the path's and not the picture's.
std::vector<std::uint8_t> yuyvFrame(const UvcCameraMode& mode) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(mode.width) * mode.height * 2);
    for (std::size_t k = 0; k < bytes.size(); k += 2) {
        bytes[k] = static_cast<std::uint8_t>(16 + (k / 2) % 220);
        bytes[k + 1] = 128;
    }
    return bytes;
}

// CPU time of the whole process, every thread: libusb's event thread and umockdev's, which answers
// for the camera, are in this process too.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// Arguments: width, height of the whole frame (both views), payload bytes (0: the frame in one
// payload, header included). Each iteration is one frame given by UvcFrameSource; the counters
// are per frame the camera finished, since libuvc keeps only the newest when the host is slower.
void BM_EmulatedUvcFrame(benchmark::State& state) {
    const UvcCameraMode mode{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), {k30Fps}};
    const std::vector<std::uint8_t> frame = yuyvFrame(mode);
    EmulatedUsb usb;
    UvcCameraSpec spec;
    spec.modes = {mode};
    spec.payload_bytes = state.range(2) > 0 ? static_cast<std::uint32_t>(state.range(2))
                                            : static_cast<std::uint32_t>(frame.size() + kHeaderBytes);
    EmulatedUvcCamera camera(usb.testbed(), spec, [&](int, const UvcCameraMode&) { return frame; });
    camera.setPaced(false);
    UvcOptions options;
    options.vendor = spec.vendor;
    options.product = spec.product;
    options.timeout_ms = 3000;
    std::optional<UvcFrameSource> source;
    try {
        source.emplace(options);
        if (!source->next()) {
            state.SkipWithError("the emulated camera gave no first frame");
            return;
        }
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    const int sent_before = camera.framesSent();
    const auto started = std::chrono::steady_clock::now();
    const double cpu_started = processCpuMs();
    for (auto _ : state) {
        std::optional<StereoFrame> got = source->next();
        if (!got) {
            state.SkipWithError("the emulated camera's stream ended");
            return;
        }
        benchmark::DoNotOptimize(got->left.data);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    const double cpu = processCpuMs() - cpu_started;
    const int sent = camera.framesSent() - sent_before;
    state.counters["frames_sent"] = sent;
    state.counters["ms_per_frame_sent"] = sent > 0 ? ms / sent : -1;
    state.counters["cpu_ms_per_frame_sent"] = sent > 0 ? cpu / sent : -1;
    state.counters["payloads_per_frame"] =
        static_cast<double>((frame.size() + spec.payload_bytes - kHeaderBytes - 1) / (spec.payload_bytes - kHeaderBytes));
    state.SetBytesProcessed(static_cast<std::int64_t>(sent) * static_cast<std::int64_t>(frame.size()));
}
BENCHMARK(BM_EmulatedUvcFrame)
    ->ArgNames({"width", "height", "payload"})
    ->Args({640, 240, 0})
    ->Args({1280, 480, 0})
    ->Args({1280, 480, 65536})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// UvcFrameSource's own share of a frame, the same with a real camera: YUYV to BGR, each view
// straight from the frame's bytes (decodeStereoFrame).
void BM_DecodeAndSplitYuyv(benchmark::State& state) {
    const UvcCameraMode mode{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), {k30Fps}};
    const std::vector<std::uint8_t> frame = yuyvFrame(mode);
    for (auto _ : state) {
        auto views = decodeStereoFrame(frame.data(), frame.size(), mode.width, mode.height, PixelCoding::Yuyv,
                                       FrameFormat{});
        benchmark::DoNotOptimize(views.first.data);
    }
}
BENCHMARK(BM_DecodeAndSplitYuyv)
    ->ArgNames({"width", "height"})
    ->Args({640, 240})
    ->Args({1280, 480})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace landsite

int main(int argc, char** argv) {
    {
        // Asked of a live testbed, as the tests do: umockdev answers from the environment it sets up.
        const landsite::test::EmulatedUsb usb;
        if (!usb.active()) {
            std::fprintf(stderr, "landsite_usb_bench: run it under umockdev-wrapper (umockdev-wrapper %s), "
                                 "or libusb sees this machine's own USB buses\n", argv[0]);
            return 1;
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
