#pragma once
#include <cstdint>
#include <vector>

#include "landsite/core/Image.h"
#include "landsite/core/Point.h"

namespace landsite {

// What one capture gives: the reference (right) camera's rectified image and the points that
// stereo produced from it, each knowing its pixel. The thesis's Cloud without the analysis in it.
struct Scene {
    std::int64_t timestamp = 0;  // seconds since the epoch when the frame was taken
    std::vector<Point> points;
    Image image;

    int width() const { return image.width; }
    int height() const { return image.height; }
};

}  // namespace landsite
