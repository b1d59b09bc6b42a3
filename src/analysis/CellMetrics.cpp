#include "landsite/analysis/CellMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace landsite {
namespace {

using Eigen::Vector3d;

// Residual scatter below this fraction of the distance from the camera (1 micrometre at 1 m) is
// float rounding of exact points, not a distribution worth a kurtosis.
constexpr double kRoundingScale = 1e-6;

}  // namespace

PlaneAxes planeAxes(const Vector3d& normal) {
    PlaneAxes axes;
    const Vector3d x_in_plane = Vector3d::UnitX() - normal.x() * normal;
    if (x_in_plane.norm() > 0.1) {
        axes.x = x_in_plane.normalized();
        axes.y = normal.cross(axes.x);
        if (axes.y.y() < 0) axes.y = -axes.y;
    } else {
        axes.y = (Vector3d::UnitY() - normal.y() * normal).normalized();
        axes.x = normal.cross(axes.y);
        if (axes.x.x() < 0) axes.x = -axes.x;
    }
    return axes;
}

CellMetrics measureCell(std::span<const Vector3d> points, const PlaneFit& plane, std::vector<float>* distances) {
    CellMetrics m;
    if (points.empty()) return m;
    if (distances) distances->resize(points.size());
    float* distance_out = distances ? distances->data() : nullptr;
    const Vector3d& n = plane.normal;
    const double h = plane.offset;
    const PlaneAxes axes = planeAxes(n);
    const double n_count = static_cast<double>(points.size());

    // One pass: raw moments of the signed distances about 0 give the central ones below without
    // cancellation, because every fit leaves the distances a mean far smaller than their spread
    // (exactly 0 for Tls and Ols, whose planes pass through the centroid).
    double sum = 0, sum2 = 0, sum3 = 0, sum4 = 0, largest = 0;
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (const Vector3d& p : points) {
        const double d = n.dot(p) - h;
        if (distance_out) *distance_out++ = static_cast<float>(d);
        const double d2 = d * d;
        sum += d;
        sum2 += d2;
        sum3 += d2 * d;
        sum4 += d2 * d2;
        largest = std::max(largest, std::abs(d));
        const double a = axes.x.dot(p), b = axes.y.dot(p);
        x_lo = std::min(x_lo, a);
        x_hi = std::max(x_hi, a);
        y_lo = std::min(y_lo, b);
        y_hi = std::max(y_hi, b);
    }
    m.rms_m = std::sqrt(sum2 / n_count);
    m.max_residual_m = largest;

    const double mean = sum / n_count, e2 = sum2 / n_count, e3 = sum3 / n_count, e4 = sum4 / n_count;
    const double mean2 = mean * mean;
    const double m2 = e2 - mean2;
    const double m4 = e4 - 4 * mean * e3 + 6 * mean2 * e2 - 3 * mean2 * mean2;
    const double rounding = kRoundingScale * std::max(1.0, plane.centroid.norm());
    if (m2 > rounding * rounding) m.kurtosis = m4 / (m2 * m2) - 3.0;

    m.size_m = Eigen::Vector2d(x_hi - x_lo, y_hi - y_lo);
    const Vector3d on_plane = plane.centroid - (n.dot(plane.centroid) - h) * n;
    const double a0 = axes.x.dot(on_plane), b0 = axes.y.dot(on_plane);
    auto corner = [&](double a, double b) { return Vector3d(on_plane + (a - a0) * axes.x + (b - b0) * axes.y); };
    m.corners = {corner(x_lo, y_lo), corner(x_hi, y_lo), corner(x_hi, y_hi), corner(x_lo, y_hi)};
    return m;
}

double windowedMaxResidual(std::span<const Vector3d> points, std::span<const std::array<int, 2>> pixels,
                           int width, int height, const PlaneFit& plane, RoughnessScratch& s) {
    std::vector<float> distances(points.size());
    std::vector<std::uint32_t> padded(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        distances[k] = static_cast<float>(plane.normal.dot(points[k]) - plane.offset);
        padded[k] = static_cast<std::uint32_t>((pixels[k][0] + 1) * (width + 2) + pixels[k][1] + 1);
    }
    return windowedMaxResidual(distances, padded, width, height, s);
}

double windowedMaxResidual(std::span<const float> distances, std::span<const std::uint32_t> padded_pixels,
                           int width, int height, RoughnessScratch& s, double* relief) {
    constexpr float kMinWindowPoints = 3;
    if (relief) *relief = 0;
    if (distances.empty() || width <= 0 || height <= 0) return 0;
    // The cell's pixels with a border of one empty pixel all round, so that no window needs a
    // bounds check and the row pass below vectorises.
    const std::size_t stride = static_cast<std::size_t>(width) + 2;
    const std::size_t padded = stride * (static_cast<std::size_t>(height) + 2);
    s.sum.assign(padded, 0.0f);
    s.count.assign(padded, 0.0f);
    for (std::size_t k = 0; k < distances.size(); ++k) {
        s.sum[padded_pixels[k]] += distances[k];
        s.count[padded_pixels[k]] += 1.0f;
    }
    // Box sums along each row; every entry a window reads is written, so nothing needs clearing.
    s.row_sum.resize(padded);
    s.row_count.resize(padded);
    for (std::size_t i = 1; i + 1 < padded; ++i) {
        s.row_sum[i] = s.sum[i - 1] + s.sum[i] + s.sum[i + 1];
        s.row_count[i] = s.count[i - 1] + s.count[i] + s.count[i + 1];
    }
    float lowest = 0, highest = 0;
    for (const std::uint32_t i : padded_pixels) {
        const float count = s.row_count[i - stride] + s.row_count[i] + s.row_count[i + stride];
        if (count < kMinWindowPoints) continue;
        const float mean = (s.row_sum[i - stride] + s.row_sum[i] + s.row_sum[i + stride]) / count;
        lowest = std::min(lowest, mean);
        highest = std::max(highest, mean);
    }
    if (relief) *relief = static_cast<double>(highest) - lowest;
    return std::max(highest, -lowest);
}

}  // namespace landsite
