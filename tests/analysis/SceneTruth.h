#pragma once
// What the ground truth of a synthetic scene says about one analysis cell: whether it lies wholly
// on a surface, whether it is truly hazardous, whether it lies in a clear area. Shared by the
// acceptance tests and the fit-accuracy sweep.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::acceptance {

inline constexpr double kPi = 3.14159265358979323846;

inline double slopeOf(const Eigen::Vector3d& normal, const Eigen::Vector3d& up) {
    return std::acos(std::clamp(std::abs(normal.normalized().dot(up)), 0.0, 1.0)) * 180.0 / kPi;
}

inline double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    // Normals are lines: n and -n are the same plane.
    return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180.0 / kPi;
}

// Every pixel of the cell sees object `id` through a face with normal `face` (no hole either).
inline bool cellWhollyOn(const GroundTruth& t, const GridBinning::PixelBounds& b, int id,
                         const Eigen::Vector3d& face) {
    const Eigen::Vector3f f = face.cast<float>();
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j) {
            const std::size_t k = t.index(i, j);
            if (t.object_ids[k] != id || t.labels[k] == SurfaceLabel::Hole) return false;
            if ((t.normals[k] - f).norm() > 1e-5f) return false;
        }
    return true;
}

// Every pixel of the cell sees a ground point inside `area`.
inline bool cellInside(const GroundTruth& t, const GridBinning::PixelBounds& b, const ClearArea& area) {
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j) {
            if (t.object_ids[t.index(i, j)] != 0) return false;
            const Eigen::Vector3d p = t.point(i, j);
            if (!area.contains(p.x(), p.y())) return false;
        }
    return true;
}

inline bool cellAllHole(const GroundTruth& t, const GridBinning::PixelBounds& b) {
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j)
            if (t.label(i, j) != SurfaceLabel::Hole) return false;
    return true;
}

// The truth of a cell over the pixels that gave it points: what the analysis could have seen.
struct CellHazard {
    int points = 0;
    double height_range_m = 0;  // highest minus lowest true surface height under the points
    double mean_slope_deg = 0;  // slope of the mean of the true normals: the cell's true tilt
    double steep_share = 0;     // share of the points on a surface steeper than the slope limit

    // An edge, a step or debris higher than `max_step_m`, or a surface steeper than the limit.
    bool hazardous(double max_step_m, double max_slope_deg) const {
        return points > 0 && (height_range_m > max_step_m || mean_slope_deg > max_slope_deg);
    }
};

inline CellHazard cellHazard(const Scene& scene, const GroundTruth& t, const GridAnalysis& a, int r, int c,
                             double max_slope_deg) {
    CellHazard h;
    double lo = 1e300, hi = -1e300;
    int steep = 0;
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    for (const std::uint32_t k : a.binning.cell(r, c)) {
        const Point& p = scene.points[k];
        const Eigen::Vector3d n = t.normals[t.index(p.i, p.j)].cast<double>();
        const double height = t.heightAboveGround(t.point(p.i, p.j));
        lo = std::min(lo, height);
        hi = std::max(hi, height);
        normal_sum += n;
        if (slopeOf(n, t.up) > max_slope_deg) ++steep;
        ++h.points;
    }
    if (h.points > 0) {
        h.height_range_m = hi - lo;
        h.mean_slope_deg = slopeOf(normal_sum, t.up);
        h.steep_share = double(steep) / h.points;
    }
    return h;
}

}  // namespace landsite::acceptance
