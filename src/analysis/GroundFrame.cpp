#include "landsite/analysis/GroundFrame.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

using Eigen::Vector3d;

struct GroundCell {
    Vector3d centroid, normal;
    double weight;  // points: a full cell outweighs a sliver at the image edge
};

std::vector<GroundCell> planarCells(std::span<const CellResult> cells) {
    std::vector<GroundCell> out;
    for (const CellResult& c : cells)
        if (c.has_plane) out.push_back({c.centroid, c.normal, static_cast<double>(c.points)});
    return out;
}

// A plane n . X = d with n pointing at the camera (the origin): d < 0 for a plane in front.
struct Plane {
    Vector3d normal;
    double offset;
};

Plane orientedTowardCamera(Vector3d normal, double offset) {
    if (offset > 0) return {-normal, -offset};
    return {normal, offset};
}

bool agrees(const GroundCell& cell, const Plane& plane, double max_distance, double min_cos) {
    return std::abs(plane.normal.dot(cell.centroid) - plane.offset) <= max_distance &&
           std::abs(plane.normal.dot(cell.normal)) >= min_cos;
}

double agreeingWeight(const std::vector<GroundCell>& cells, const Plane& plane, double max_distance, double min_cos,
                      int* count = nullptr) {
    double weight = 0;
    int n = 0;
    for (const GroundCell& c : cells)
        if (agrees(c, plane, max_distance, min_cos)) {
            weight += c.weight;
            ++n;
        }
    if (count) *count = n;
    return weight;
}

// The weighted total least squares plane of the agreeing cells' centroids. When the centroids do
// not span a plane (a single row of cells) the weighted mean normal stands in for it.
Plane refit(const std::vector<GroundCell>& cells, const Plane& plane, double max_distance, double min_cos) {
    double total = 0;
    Vector3d mean = Vector3d::Zero(), normal_sum = Vector3d::Zero();
    for (const GroundCell& c : cells)
        if (agrees(c, plane, max_distance, min_cos)) {
            total += c.weight;
            mean += c.weight * c.centroid;
            normal_sum += c.weight * (c.normal.dot(plane.normal) < 0 ? -c.normal : c.normal);
        }
    if (total <= 0) return plane;
    mean /= total;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const GroundCell& c : cells)
        if (agrees(c, plane, max_distance, min_cos)) {
            const Vector3d d = c.centroid - mean;
            scatter += c.weight * d * d.transpose();
        }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter / total);
    const Vector3d values = eigen.eigenvalues();  // ascending
    // The centroids span a plane when the middle spread is well above the smallest.
    Vector3d normal = values(1) > 25.0 * std::max(values(0), 1e-12) ? Vector3d(eigen.eigenvectors().col(0))
                                                                       : Vector3d(normal_sum.normalized());
    if (normal.dot(plane.normal) < 0) normal = -normal;
    return orientedTowardCamera(normal, normal.dot(mean));
}

// The offset along a given vertical that the most cell weight agrees with: the heaviest window of
// width 2 max_distance over the sorted offsets, then the weighted median inside it.
std::optional<double> robustOffset(const std::vector<GroundCell>& cells, const Vector3d& up, double max_distance,
                                   double min_cos, int& inliers) {
    std::vector<std::pair<double, double>> offsets;  // (offset, weight)
    for (const GroundCell& c : cells)
        if (std::abs(c.normal.dot(up)) >= min_cos) offsets.emplace_back(up.dot(c.centroid), c.weight);
    if (offsets.empty()) return std::nullopt;
    std::sort(offsets.begin(), offsets.end());
    std::size_t best_lo = 0, best_hi = 0, lo = 0;
    double window = 0, best = -1;
    for (std::size_t hi = 0; hi < offsets.size(); ++hi) {
        window += offsets[hi].second;
        while (offsets[hi].first - offsets[lo].first > 2 * max_distance) window -= offsets[lo++].second;
        if (window > best) {
            best = window;
            best_lo = lo;
            best_hi = hi;
        }
    }
    inliers = static_cast<int>(best_hi - best_lo + 1);
    double half = 0.5 * best, running = 0;
    for (std::size_t k = best_lo; k <= best_hi; ++k) {
        running += offsets[k].second;
        if (running >= half) return offsets[k].first;
    }
    return offsets[best_hi].first;
}

std::optional<Plane> ransacPlane(const std::vector<GroundCell>& cells, const GroundFitOptions& options,
                                 double min_cos) {
    if (cells.size() < 3) return std::nullopt;
    // Candidates are scored on at most ~300 cells spread over the grid: enough to tell the ground
    // from a box top, where every cell of a fine grid would cost 50x more for the same choice.
    // The refit below uses every cell.
    constexpr std::size_t kScoringCells = 300;
    std::vector<GroundCell> spread;
    const std::size_t stride = (cells.size() + kScoringCells - 1) / kScoringCells;
    if (stride > 1)
        for (std::size_t k = 0; k < cells.size(); k += stride) spread.push_back(cells[k]);
    const std::vector<GroundCell>& scoring = stride > 1 ? spread : cells;
    std::mt19937 rng(20261214);  // fixed: the same scene always gives the same ground
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    std::optional<Plane> best;
    double best_weight = 0;
    for (int it = 0; it < options.iterations; ++it) {
        const std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
        if (a == b || b == c || a == c) continue;
        const Vector3d n = (cells[b].centroid - cells[a].centroid).cross(cells[c].centroid - cells[a].centroid);
        const double span = n.norm();
        // Three nearly collinear centroids say nothing about the plane.
        const double scale = (cells[b].centroid - cells[a].centroid).norm() * (cells[c].centroid - cells[a].centroid).norm();
        if (!(span > 0.05 * scale) || !(span > 1e-12)) continue;
        const Vector3d normal = n / span;
        const Plane plane = orientedTowardCamera(normal, normal.dot(cells[a].centroid));
        const double weight = agreeingWeight(scoring, plane, options.max_distance_m, min_cos);
        if (weight > best_weight) {
            best_weight = weight;
            best = plane;
        }
    }
    if (!best) return std::nullopt;
    // Two rounds of refitting to the agreeing cells settle the plane.
    Plane plane = refit(cells, *best, options.max_distance_m, min_cos);
    plane = refit(cells, plane, options.max_distance_m, min_cos);
    return plane;
}

void setAxes(GroundFrame& frame) {
    const Vector3d& up = frame.up;
    const Vector3d x_in_plane = Vector3d::UnitX() - Vector3d::UnitX().dot(up) * up;
    if (x_in_plane.norm() > 0.1) {
        frame.axis_u = x_in_plane.normalized();
        frame.axis_v = frame.axis_u.cross(up);
    } else {  // the camera's x axis nearly vertical: take its y axis instead
        const Vector3d y_in_plane = Vector3d::UnitY() - Vector3d::UnitY().dot(up) * up;
        frame.axis_v = y_in_plane.normalized();
        frame.axis_u = up.cross(frame.axis_v);
    }
}

}  // namespace

Vector3d upTowardCamera(std::span<const CellResult> cells, const Vector3d& up) {
    double along = 0;
    // A cell holding a point that is not a number has no centroid: summed, it would make the
    // whole sum NaN and turn the vertical away from the camera, and the ground with it.
    for (const CellResult& c : cells)
        if (c.points > 0 && c.centroid.allFinite()) along += up.dot(c.centroid) * c.points;
    return along > 0 ? Vector3d(-up) : up;
}

GroundFrame estimateGroundFrame(std::span<const CellResult> cells, const std::optional<Vector3d>& up,
                                const GroundFitOptions& options) {
    GroundFrame frame;
    const std::vector<GroundCell> planar = planarCells(cells);
    frame.fitted_cells = static_cast<int>(planar.size());
    const double min_cos = std::cos(radians(options.max_angle_deg));
    std::optional<Plane> plane;
    if (up) {
        const Vector3d vertical = upTowardCamera(cells, up->normalized());
        frame.up = vertical;
        int inliers = 0;
        if (const auto offset = robustOffset(planar, vertical, options.max_distance_m, min_cos, inliers)) {
            plane = Plane{vertical, *offset};
            frame.inlier_cells = inliers;
        }
    } else {
        plane = ransacPlane(planar, options, min_cos);
        if (plane) {
            int inliers = 0;
            agreeingWeight(planar, *plane, options.max_distance_m, min_cos, &inliers);
            frame.inlier_cells = inliers;
        }
    }
    if (!plane || plane->offset >= 0 || frame.inlier_cells < options.min_inliers) {
        frame.inlier_cells = plane ? frame.inlier_cells : 0;
        setAxes(frame);
        return frame;
    }
    frame.valid = true;
    frame.up = plane->normal;
    frame.offset = plane->offset;
    frame.origin = frame.offset * frame.up;
    frame.camera_height_m = -frame.offset;
    frame.camera_tilt_deg = degrees(std::acos(std::clamp(-frame.up.z(), -1.0, 1.0)));
    setAxes(frame);
    return frame;
}

}  // namespace landsite
