#include "landsite/synth/SurfaceLabel.h"

#include "landsite/core/Error.h"

namespace landsite {
namespace {
constexpr const char* kNames[kSurfaceLabelCount] = {"none", "ground", "pallet", "box",  "barrel",
                                                    "ramp", "step",   "debris", "hole"};
}

const char* toString(SurfaceLabel label) {
    const auto k = static_cast<int>(label);
    return k >= 0 && k < kSurfaceLabelCount ? kNames[k] : "unknown";
}

SurfaceLabel parseSurfaceLabel(const std::string& text) {
    for (int k = 0; k < kSurfaceLabelCount; ++k)
        if (text == kNames[k]) return static_cast<SurfaceLabel>(k);
    throw InputError("unknown surface label '" + text + "'");
}

}  // namespace landsite
