// Feeds arbitrary bytes to the parser of a UVC camera's VideoStreaming descriptors, as a camera's
// configuration descriptor (the interface's `extra` bytes) may carry them: `landsite devices`
// reads every connected camera's, so bad firmware must never make it read outside them. What
// comes back is modes that describe themselves, at most one per 26-byte frame descriptor.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "FuzzChecks.h"
#include "landsite/capture/UsbDevices.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A copy of exactly `size` bytes, so that AddressSanitizer sees a read one past the end.
    const std::vector<std::uint8_t> bytes(data, data + size);
    const std::vector<landsite::UsbVideoMode> modes = landsite::parseVideoStreamingModes(bytes.data(), bytes.size());
    if (modes.size() > size / 26) landsite::fuzz::failCheck("more modes than frame descriptors fit in the bytes");
    for (const landsite::UsbVideoMode& mode : modes) {
        if (mode.intervals.size() > 255) landsite::fuzz::failCheck("more intervals than bFrameIntervalType can list");
        if (landsite::describeVideoMode(mode).empty()) landsite::fuzz::failCheck("a mode with no description");
    }
    return 0;
}
