#pragma once
#include <cstdint>

namespace landsite {

// One 3D point with the reference-image pixel it came from, as the thesis's Point:
// x, y, z in metres in the camera frame (x right, y down in the image, z along the optical axis),
// r, g, b the colour (0..maxval of the scene's image), i the pixel row, j the pixel column,
// d the disparity as the camera reported it (an integer, Triclops' 16-bit units or pixels).
struct Point {
    float x = 0, y = 0, z = 0;
    float r = 0, g = 0, b = 0;
    std::int32_t i = 0, j = 0, d = 0;
};

}  // namespace landsite
