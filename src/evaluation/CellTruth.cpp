#include "landsite/evaluation/CellTruth.h"

#include <algorithm>
#include <cmath>

#include "landsite/core/Units.h"

namespace landsite {

double slopeAgainstDeg(const Eigen::Vector3d& normal, const Eigen::Vector3d& up) {
    return lineAngleDeg(normal, up);
}

double lineAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double na = a.norm(), nb = b.norm();
    if (na == 0 || nb == 0) return 90.0;
    return degrees(std::acos(std::clamp(std::abs(a.dot(b)) / (na * nb), 0.0, 1.0)));
}

double heightAboveTrueGround(const GroundTruth& truth, const Eigen::Vector3d& point) {
    const SceneObject& ground = truth.objects.front();
    const Eigen::Vector3d& n = ground.top_normal;
    // p = q + h up with q on the plane: (p - c) . n = h (up . n).
    const double along = truth.up.dot(n);
    return (point - ground.centre).dot(n) / (std::abs(along) > 1e-9 ? along : 1.0);
}

bool cellWhollyOn(const GroundTruth& t, const GridBinning::PixelBounds& b, int id, const Eigen::Vector3d& face) {
    const Eigen::Vector3f f = face.cast<float>();
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j) {
            const std::size_t k = t.index(i, j);
            if (t.object_ids[k] != id || t.labels[k] == SurfaceLabel::Hole) return false;
            if ((t.normals[k] - f).norm() > 1e-5f) return false;
        }
    return true;
}

bool holdsAnEdge(const Scene& scene, const GroundTruth& t, std::span<const std::uint32_t> point_indices,
                 double distance_m, double step_m) {
    const double f = t.camera.focal_px;
    const double d2 = distance_m * distance_m;
    for (const std::uint32_t k : point_indices) {
        const Point& p = scene.points[k];
        const std::size_t pixel = t.index(p.i, p.j);
        if (t.object_ids[pixel] < 0) continue;
        const Eigen::Vector3d q = t.point(p.i, p.j);
        const double h = t.heightAboveGround(q);
        // A pixel spans at least z / f on the ground: the window reaches distance_m, at most 8 pixels.
        const int reach = std::clamp(static_cast<int>(std::ceil(distance_m * f / std::max(1e-3, double(t.depth[pixel])))), 1, 8);
        for (int di = -reach; di <= reach; ++di)
            for (int dj = -reach; dj <= reach; ++dj) {
                const int i = p.i + di, j = p.j + dj;
                if (i < 0 || j < 0 || i >= t.height() || j >= t.width() || t.object_ids[t.index(i, j)] < 0) continue;
                const Eigen::Vector3d r = t.point(i, j);
                const double dh = t.heightAboveGround(r) - h;
                if (std::abs(dh) <= step_m) continue;
                // Next to it in the image, a jump is an edge however far apart the two lie on the
                // ground: the ground between them is hidden behind the higher one.
                if (std::abs(di) <= 1 && std::abs(dj) <= 1) return true;
                const Eigen::Vector3d along = (r - q) - t.up.dot(r - q) * t.up;
                if (along.squaredNorm() <= d2) return true;
            }
    }
    return false;
}

CellHazard cellHazard(const Scene& scene, const GroundTruth& t, std::span<const std::uint32_t> point_indices,
                      double max_slope_deg) {
    CellHazard h;
    double lo = 1e300, hi = -1e300;
    int steep = 0;
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d point_sum = Eigen::Vector3d::Zero();
    for (const std::uint32_t k : point_indices) {
        const Point& p = scene.points[k];
        const std::size_t pixel = t.index(p.i, p.j);
        if (t.object_ids[pixel] < 0) continue;  // nothing there in truth: a point stereo invented
        const Eigen::Vector3d n = t.normals[pixel].cast<double>();
        const Eigen::Vector3d q = t.point(p.i, p.j);
        const double height = t.heightAboveGround(q);
        lo = std::min(lo, height);
        hi = std::max(hi, height);
        normal_sum += n;
        point_sum += q;
        if (slopeAgainstDeg(n, t.up) > max_slope_deg) ++steep;
        ++h.points;
    }
    if (h.points == 0) return h;
    h.height_range_m = hi - lo;
    h.mean_slope_deg = slopeAgainstDeg(normal_sum, t.up);
    h.steep_share = double(steep) / h.points;
    if (normal_sum.norm() > 0) {
        const Eigen::Vector3d n = normal_sum.normalized();
        const Eigen::Vector3d centroid = point_sum / h.points;
        double below = 0, above = 0;
        for (const std::uint32_t k : point_indices) {
            const Point& p = scene.points[k];
            if (t.object_ids[t.index(p.i, p.j)] < 0) continue;
            const double d = (t.point(p.i, p.j) - centroid).dot(n);
            below = std::min(below, d);
            above = std::max(above, d);
        }
        h.relief_m = above - below;
    }
    return h;
}

std::vector<std::uint8_t> trulyClearCells(const GroundTruth& t, const GridBinning& binning, double max_slope_deg) {
    const int rows = binning.rows(), cols = binning.cols();
    const float min_cos = static_cast<float>(std::cos(radians(max_slope_deg)));
    const Eigen::Vector3f up = t.up.cast<float>();
    // First each cell on its own: every pixel on level ground.
    std::vector<std::uint8_t> level(static_cast<std::size_t>(rows) * cols, 0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const GridBinning::PixelBounds b = binning.pixelBounds(r, c);
            bool ok = b.x1 > b.x0 && b.y1 > b.y0;
            for (int i = b.y0; i < b.y1 && ok; ++i)
                for (int j = b.x0; j < b.x1 && ok; ++j) {
                    const std::size_t k = t.index(i, j);
                    ok = t.object_ids[k] == 0 && std::abs(t.normals[k].dot(up)) >= min_cos;
                }
            level[static_cast<std::size_t>(r) * cols + c] = ok;
        }
    // Then with the ring of neighbours.
    std::vector<std::uint8_t> clear(level.size(), 0);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            bool ok = true;
            for (int dr = -1; dr <= 1 && ok; ++dr)
                for (int dc = -1; dc <= 1 && ok; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) continue;
                    ok = level[static_cast<std::size_t>(rr) * cols + cc] != 0;
                }
            clear[static_cast<std::size_t>(r) * cols + c] = ok;
        }
    return clear;
}

}  // namespace landsite
