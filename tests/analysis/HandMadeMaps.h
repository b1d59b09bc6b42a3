#pragma once
// Elevation maps made by hand, for the footprint's and the memory's tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/ElevationMap.h"

namespace landsite {

using Eigen::Vector2d;

// A w x h map at `res` whose every cell holds `n` points at height h(u, v), each with depth sigma
// `point_sigma`, its mean's sigma point_sigma / sqrt(n) plus independent noise of that size when
// `rng` is given.
template <typename Height>
ElevationMap makeMap(int w, int h, double res, Height height, double point_sigma = 0.01, std::uint32_t n = 50,
                     std::mt19937* rng = nullptr) {
    ElevationMap m;
    m.resolution_m = res;
    m.width = w;
    m.height = h;
    m.origin = Vector2d(-0.5 * (w - 1) * res, -0.5 * (h - 1) * res);
    const std::size_t size = m.size();
    m.count.assign(size, n);
    m.mean_m.assign(size, 0.0f);
    m.mean_sigma_m.assign(size, static_cast<float>(point_sigma / std::sqrt(double(n))));
    m.point_sigma_m.assign(size, static_cast<float>(point_sigma));
    m.spread_m.assign(size, static_cast<float>(point_sigma));
    m.min_m.assign(size, 0.0f);
    m.max_m.assign(size, 0.0f);
    m.second_m.assign(size, 0.0f);
    m.filled.assign(size, 0);
    m.in_view.assign(size, 1);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t k = m.index(x, y);
            const Vector2d g = m.centre(x, y);
            double z = height(g.x(), g.y());
            if (rng) z += m.mean_sigma_m[k] * normal(*rng);
            m.mean_m[k] = static_cast<float>(z);
            m.min_m[k] = static_cast<float>(z - 2 * point_sigma);
            m.second_m[k] = static_cast<float>(z + 2 * point_sigma);
            m.max_m[k] = static_cast<float>(z + 2.5 * point_sigma);
        }
    return m;
}

inline AnalysisOptions vehicle(double radius = 0.5, double margin = 0.25) {
    AnalysisOptions o;
    o.vehicle_radius_m = radius;
    o.margin_m = margin;
    o.check();
    return o;
}

}  // namespace landsite
