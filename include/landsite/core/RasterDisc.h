#pragma once
// The raster pixels a disc covers: what the judges count under a vehicle, the map cells the view
// shows under a pick, synth's holes.
#include <cmath>

#include <Eigen/Core>

namespace landsite {

// Calls visit(x, y) for each pixel (x, y) whose centre is within `radius_px` of `centre_px`, the
// rim included, row by row. Both are in pixels, pixel (x, y)'s centre at (x, y). Pixels off the
// raster are visited too: callers that count "unknown" or "unseen" shares need them.
template <class Visit>
void forEachPixelInDisc(const Eigen::Vector2d& centre_px, double radius_px, Visit&& visit) {
    const double r2 = radius_px * radius_px;
    const int x0 = static_cast<int>(std::floor(centre_px.x() - radius_px));
    const int x1 = static_cast<int>(std::ceil(centre_px.x() + radius_px));
    const int y1 = static_cast<int>(std::ceil(centre_px.y() + radius_px));
    for (int y = static_cast<int>(std::floor(centre_px.y() - radius_px)); y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if ((Eigen::Vector2d(x, y) - centre_px).squaredNorm() <= r2) visit(x, y);
}

}  // namespace landsite
