#pragma once
#include <Eigen/Core>

namespace landsite {

// A rectified stereo pair as the synthetic scenes see it: the reference (right) camera's pinhole
// model plus the baseline that turns depth into disparity, d = f * B / z. The frame is the
// thesis's: x right, y down (image rows), z along the optical axis; pixel (i, j) is row i, column j.
struct StereoCamera {
    int width = 640;
    int height = 480;
    double focal_px = 493.0;  // the Bumblebee2's 3.8 mm lens at 640 x 480: about 66 degrees across
    double baseline_m = 0.12;
    double cx = 319.5;  // principal point, pixels (the image centre)
    double cy = 239.5;

    // The Bumblebee2-like camera at any size: the field of view of 640 x 480 kept, so that a bigger
    // image sees the same ground with more pixels.
    static StereoCamera bumblebee2(int width = 640, int height = 480);

    // Direction of the ray through pixel (i, j), scaled so that its z is 1: t along it is depth.
    Eigen::Vector3d ray(double i, double j) const {
        return {(j - cx) / focal_px, (i - cy) / focal_px, 1.0};
    }
    double disparity(double depth_m) const { return focal_px * baseline_m / depth_m; }
    double depth(double disparity_px) const { return focal_px * baseline_m / disparity_px; }
    double horizontalFovDeg() const;

    // Throws OptionsError naming the first value out of range.
    void check() const;
};

}  // namespace landsite
