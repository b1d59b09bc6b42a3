#pragma once
// The scenes the app tests open: flat ground 5 m below a downward camera (the analysis's default
// up, +z, is the optical axis) with a 40-degree ramp over the right part of the image, seen through
// a pinhole, a little noise on 1/z as stereo gives. The ramp starts at column 0.7 * width, so with
// a 5 x 5 grid the middle cell (2, 2) is flat and safe and column 4 is steep and unsafe.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "common/TempFolder.h"
#include "landsite/core/Scene.h"
#include "landsite/core/Units.h"

namespace landsite::test {

inline Scene makeRampScene(int width = 200, int height = 150, std::int64_t timestamp = 1215000000,
                           unsigned seed = 7) {
    Scene scene;
    scene.timestamp = timestamp;
    scene.image = Image(width, height, 255);
    const double f = 180.0, cx = width / 2.0, cy = height / 2.0, ground = 5.0;
    const double ramp_u = (0.7 * width - cx) / f;  // where the ramp leaves the ground
    const double slope = std::tan(radians(40.0));
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.0004);  // on 1/z: about 1 cm at 5 m
    for (int i = 0; i < height; ++i)
        for (int j = 0; j < width; ++j) {
            // A checked, shaded image, so that the 2D view shows something to look at.
            const bool check = ((i / 10) + (j / 10)) % 2 == 0;
            const std::size_t k = scene.image.sampleIndex(i, j);
            scene.image.rgb[k + 0] = static_cast<std::uint16_t>(check ? 170 : 120);
            scene.image.rgb[k + 1] = static_cast<std::uint16_t>(check ? 150 : 105);
            scene.image.rgb[k + 2] = static_cast<std::uint16_t>(90 + (j * 80) / width);
            if ((i + j) % 2) continue;  // every other pixel has a point, as sparse stereo
            const double u = (j - cx) / f, v = (i - cy) / f;
            // The ramp rises towards the camera: z = ground - slope * (x - ramp_x).
            const double z = u > ramp_u ? (ground + slope * ramp_u * ground) / (1.0 + slope * u) : ground;
            const double zn = 1.0 / (1.0 / z + noise(rng));
            Point p;
            p.x = static_cast<float>(u * zn);
            p.y = static_cast<float>(v * zn);
            p.z = static_cast<float>(zn);
            p.r = scene.image.rgb[k + 0];
            p.g = scene.image.rgb[k + 1];
            p.b = scene.image.rgb[k + 2];
            p.i = i;
            p.j = j;
            p.d = static_cast<std::int32_t>(std::lround(f * 0.12 / zn * 16));
            scene.points.push_back(p);
        }
    return scene;
}


}  // namespace landsite::test
