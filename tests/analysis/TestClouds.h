#pragma once
// Small generated clouds for the analysis tests: planes seen through a pinhole camera, with the
// noise of stereo (on 1/z, i.e. on the disparity) and nothing else.
#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "landsite/core/Scene.h"
#include "landsite/core/Units.h"

namespace landsite::test {

struct Pinhole {
    double f = 500, cx = 320, cy = 240;
    int width = 640, height = 480;
};

struct PixelRect {
    int x0, x1, y0, y1;  // [x0, x1) x [y0, y1)
};


// A unit vector `tilt` degrees from `up`, leaning towards the azimuth measured about up.
inline Eigen::Vector3d tiltedNormal(const Eigen::Vector3d& up_in, double tilt_deg, double azimuth_deg) {
    const Eigen::Vector3d up = up_in.normalized();
    const Eigen::Vector3d helper = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = up.cross(helper).normalized();
    const Eigen::Vector3d e2 = up.cross(e1);
    const double t = radians(tilt_deg), a = radians(azimuth_deg);
    return std::cos(t) * up + std::sin(t) * (std::cos(a) * e1 + std::sin(a) * e2);
}

// The point of the plane n . X = h seen by pixel (j, i), with Gaussian noise sigma_w on 1/z.
inline Point planePoint(const Pinhole& cam, const Eigen::Vector3d& n, double h, int i, int j, double noise_w) {
    const double u = (j - cam.cx) / cam.f, v = (i - cam.cy) / cam.f;
    const double z = h / (n.x() * u + n.y() * v + n.z());
    const double zn = 1.0 / (1.0 / z + noise_w);
    Point p;
    p.x = static_cast<float>(u * zn);
    p.y = static_cast<float>(v * zn);
    p.z = static_cast<float>(zn);
    p.r = p.g = p.b = 128;
    p.i = i;
    p.j = j;
    p.d = static_cast<std::int32_t>(std::lround(cam.f * 0.12 / zn));
    return p;
}

// Adds the plane's points for every pixel of `rect` (each kept with probability `coverage`).
inline void addPlane(Scene& scene, const Pinhole& cam, const Eigen::Vector3d& n, double h, PixelRect rect,
                     double sigma_w, std::mt19937& rng, double coverage = 1.0) {
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> keep(0.0, 1.0);
    for (int i = rect.y0; i < rect.y1; ++i)
        for (int j = rect.x0; j < rect.x1; ++j) {
            if (coverage < 1.0 && keep(rng) >= coverage) continue;
            scene.points.push_back(planePoint(cam, n, h, i, j, sigma_w > 0 ? sigma_w * noise(rng) : 0.0));
        }
}

inline Scene emptyScene(const Pinhole& cam) {
    Scene scene;
    scene.image = Image(cam.width, cam.height);
    return scene;
}

}  // namespace landsite::test
