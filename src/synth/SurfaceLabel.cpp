#include "landsite/synth/SurfaceLabel.h"

namespace landsite {
namespace {
constexpr const char* kNames[kSurfaceLabelCount] = {"none", "ground", "pallet", "box",  "barrel",
                                                    "ramp", "step",   "debris", "hole"};
}

const char* toString(SurfaceLabel label) {
    const auto k = static_cast<int>(label);
    return k >= 0 && k < kSurfaceLabelCount ? kNames[k] : "unknown";
}

}  // namespace landsite
