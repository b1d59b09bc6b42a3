#include "landsite/analysis/PinholeModel.h"

#include <algorithm>
#include <cmath>

namespace landsite {
namespace {

// Enough points for a fit good to a hundredth of a pixel (stereo points lie on their rays to float
// rounding); more only cost time.
constexpr std::size_t kSampleTarget = 4096;
constexpr std::size_t kMinPoints = 16;

// Least squares y = slope * x + intercept from running sums.
struct LineFit {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    void add(double x, double y) {
        n += 1;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
    }
    double varianceX() const { return sxx / n - (sx / n) * (sx / n); }
    double slope() const { return (sxy / n - (sx / n) * (sy / n)) / varianceX(); }
    double intercept() const { return sy / n - slope() * sx / n; }
    // Mean squared residual of the fitted line.
    double meanSquaredResidual() const {
        const double a = slope(), b = intercept();
        const double e = syy / n - 2 * a * sxy / n - 2 * b * sy / n + a * a * sxx / n + 2 * a * b * sx / n + b * b;
        return std::max(0.0, e);
    }
};

}  // namespace

std::optional<Eigen::Vector2d> PinholeModel::project(const Eigen::Vector3d& p) const {
    if (!(p.z() > 0)) return std::nullopt;
    return Eigen::Vector2d(fy * p.y() / p.z() + cy, fx * p.x() / p.z() + cx);
}

PinholeModel estimatePinhole(const Scene& scene) {
    PinholeModel model;
    const std::size_t step = std::max<std::size_t>(1, scene.points.size() / kSampleTarget);
    LineFit columns, rows;  // j against x/z, i against y/z
    for (std::size_t k = 0; k < scene.points.size(); k += step) {
        const Point& p = scene.points[k];
        if (!(p.z > 0) || !std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        columns.add(p.x / p.z, p.j);
        rows.add(p.y / p.z, p.i);
    }
    if (columns.n < kMinPoints) return model;
    // Points all on one column or row say nothing of the focal length along the other.
    constexpr double kMinSpread = 1e-8;
    if (!(columns.varianceX() > kMinSpread && rows.varianceX() > kMinSpread)) return model;
    model.fx = columns.slope();
    model.cx = columns.intercept();
    model.fy = rows.slope();
    model.cy = rows.intercept();
    if (!(model.fx > 0 && model.fy > 0)) return PinholeModel{};
    model.rms_px = std::sqrt(0.5 * (columns.meanSquaredResidual() + rows.meanSquaredResidual()));
    model.valid = true;
    return model;
}

}  // namespace landsite
