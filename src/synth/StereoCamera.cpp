#include "landsite/synth/StereoCamera.h"

#include <cmath>
#include <string>

#include "landsite/core/Error.h"
#include "landsite/core/Units.h"

namespace landsite {

StereoCamera StereoCamera::bumblebee2(int width, int height) {
    StereoCamera c;
    c.width = width;
    c.height = height;
    c.focal_px = 493.0 * width / 640.0;
    c.cx = 0.5 * (width - 1);
    c.cy = 0.5 * (height - 1);
    return c;
}

double StereoCamera::horizontalFovDeg() const {
    return degrees(2.0 * std::atan(0.5 * width / focal_px));
}

void StereoCamera::check() const {
    if (width < 1 || height < 1)
        throw OptionsError("--size: the camera size must be at least 1x1, not " + std::to_string(width) + "x" +
                           std::to_string(height));
    if (!(focal_px > 0.0) || !std::isfinite(focal_px))
        throw OptionsError("--focal: the camera focal length must be a positive number of pixels");
    if (!(baseline_m > 0.0) || !std::isfinite(baseline_m))
        throw OptionsError("--baseline: the camera baseline must be a positive number of metres");
    if (!std::isfinite(cx) || !std::isfinite(cy)) throw OptionsError("the camera principal point must be finite (StereoCamera::cx, cy; no flag sets it)");
}

}  // namespace landsite
