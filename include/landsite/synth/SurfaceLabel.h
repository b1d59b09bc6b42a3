#pragma once
#include <cstdint>
#include <string>

namespace landsite {

// What a pixel of a synthetic scene sees. The numbers are the values of the label image
// (<out>.labels.pgm), so they never change meaning.
enum class SurfaceLabel : std::uint8_t {
    None = 0,    // nothing within the depth limit
    Ground = 1,
    Pallet = 2,  // top and sides of the wooden pallet
    Box = 3,
    Barrel = 4,  // half barrels lying on the ground
    Ramp = 5,
    Step = 6,    // a raised plateau
    Debris = 7,
    Hole = 8,    // a region where stereo gives no points at all (the surface is in the object id)
};
inline constexpr int kSurfaceLabelCount = 9;

const char* toString(SurfaceLabel label);  // the label image's legend in the truth file

}  // namespace landsite
