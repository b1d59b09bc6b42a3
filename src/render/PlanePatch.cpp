#include "PlanePatch.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "landsite/analysis/CellMetrics.h"

namespace landsite {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The principal rectangle replaces the image-axis one only when it is this much smaller: a level
// cell's points fill a square either way, and its patch should keep the grid's lines.
constexpr double kSlantGain = 0.8;
// A run of fewer of the cell's points than this is a few stray ones (flying pixels at an edge).
constexpr double kLeastRunShare = 0.05;

// A rectangle in the plane's coordinates: its axes u (along its length) and v, and its bounds.
struct Rectangle2d {
    Vector2d u = Vector2d::UnitX(), v = Vector2d::UnitY();
    double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
    double area() const { return (u1 - u0) * (v1 - v0); }
};

Rectangle2d boundsAlong(std::span<const Vector2d> at, const Vector2d& u) {
    Rectangle2d r;
    r.u = u;
    r.v = Vector2d(-u.y(), u.x());
    r.u0 = r.v0 = std::numeric_limits<double>::infinity();
    r.u1 = r.v1 = -r.u0;
    for (const Vector2d& p : at) {
        const double a = r.u.dot(p), b = r.v.dot(p);
        r.u0 = std::min(r.u0, a);
        r.u1 = std::max(r.u1, a);
        r.v0 = std::min(r.v0, b);
        r.v1 = std::max(r.v1, b);
    }
    return r;
}

// The direction in the plane along which the points spread most.
Vector2d principalDirection(std::span<const Vector2d> at) {
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    Vector2d mean = Vector2d::Zero();
    for (const Vector2d& p : at) mean += p;
    mean /= static_cast<double>(at.size());
    for (const Vector2d& p : at) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    return solver.eigenvectors().col(1).normalized();  // eigenvalues ascend
}

// The smaller of the image-axis and the principal rectangle, its length along u.
Rectangle2d enclosingRectangle(std::span<const Vector2d> at) {
    Rectangle2d rect = boundsAlong(at, Vector2d::UnitX());
    const Vector2d principal = principalDirection(at);
    if (principal.allFinite()) {
        const Rectangle2d slanted = boundsAlong(at, principal);
        if (slanted.area() < kSlantGain * rect.area()) rect = slanted;
    }
    if (rect.v1 - rect.v0 > rect.u1 - rect.u0) {
        // Turned a quarter: u and v swap, and v keeps the right-handed order u, v.
        const Rectangle2d turned = rect;
        rect.u = turned.v;
        rect.v = -turned.u;
        rect.u0 = turned.v0;
        rect.u1 = turned.v1;
        rect.v0 = -turned.u1;
        rect.v1 = -turned.u0;
    }
    return rect;
}

// The runs of the points along `rect`'s length: rectangles of the same axes, each over points
// that leave no gap along it about as wide as the strip is across, the ones of too few points left
// out. The length is cut into bins of 3/4 of that width and a run is a stretch of occupied bins: a
// gap of 3/2 the width always leaves a bin empty, one under 3/4 never does. Linear in the points:
// every patch of Piano's 286,000 points in 8 ms where sorting them along the length took 21, each
// time the viewer takes a new scene.
std::vector<Rectangle2d> runsAlong(std::span<const Vector2d> at, const Rectangle2d& rect) {
    constexpr double kMostBins = 4096;  // a strip of no width is not worth more
    struct Bin {
        std::size_t count = 0;
        double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
    };
    const double length = rect.u1 - rect.u0;
    double wanted = length / (0.75 * (rect.v1 - rect.v0));
    if (!(wanted < kMostBins)) wanted = kMostBins;  // no width, or not finite
    const int count = std::max(1, static_cast<int>(std::ceil(wanted)));
    const double bin = length / count;
    std::vector<Bin> bins(static_cast<std::size_t>(count));
    for (const Vector2d& p : at) {
        const double a = rect.u.dot(p), b = rect.v.dot(p);
        const int k = bin > 0 ? std::clamp(static_cast<int>((a - rect.u0) / bin), 0, count - 1) : 0;
        Bin& into = bins[static_cast<std::size_t>(k)];
        ++into.count;
        into.u0 = std::min(into.u0, a);
        into.u1 = std::max(into.u1, a);
        into.v0 = std::min(into.v0, b);
        into.v1 = std::max(into.v1, b);
    }
    std::vector<Rectangle2d> runs;
    std::vector<std::size_t> sizes;
    bool in_run = false;
    for (const Bin& b : bins) {
        if (b.count == 0) {
            in_run = false;
            continue;
        }
        if (!in_run) {
            Rectangle2d run = rect;
            run.u0 = b.u0;
            run.v0 = b.v0;
            run.v1 = b.v1;
            runs.push_back(run);
            sizes.push_back(0);
            in_run = true;
        }
        Rectangle2d& run = runs.back();
        run.u1 = b.u1;
        run.v0 = std::min(run.v0, b.v0);
        run.v1 = std::max(run.v1, b.v1);
        sizes.back() += b.count;
    }
    const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
    std::vector<Rectangle2d> kept;
    for (std::size_t k = 0; k < runs.size(); ++k)
        if (sizes[k] == largest || static_cast<double>(sizes[k]) >= kLeastRunShare * static_cast<double>(at.size()))
            kept.push_back(runs[k]);
    return kept;
}

}  // namespace

PlanePatch planePatch(std::span<const Vector3d> points, const CellResult& cell) {
    if (!cell.has_plane || points.empty() || !cell.normal.allFinite() || !cell.centroid.allFinite())
        return {cell.corners};
    const Vector3d& n = cell.normal;
    // The corners lie on the plane; the centroid need not (a fit in disparity).
    const Vector3d origin = cell.centroid - n.dot(cell.centroid - cell.corners[0]) * n;
    const PlaneAxes axes = planeAxes(n);
    std::vector<Vector2d> at;
    at.reserve(points.size());
    for (const Vector3d& p : points) at.emplace_back(axes.x.dot(p - origin), axes.y.dot(p - origin));

    PlanePatch patch;
    for (const Rectangle2d& run : runsAlong(at, enclosingRectangle(at))) {
        auto corner = [&](double a, double b) {
            const Vector2d q = a * run.u + b * run.v;
            return Vector3d(origin + q.x() * axes.x + q.y() * axes.y);
        };
        patch.push_back({corner(run.u0, run.v0), corner(run.u1, run.v0), corner(run.u1, run.v1), corner(run.u0, run.v1)});
    }
    return patch;
}

std::vector<PlanePatch> planePatches(std::span<const Eigen::Vector3f> points, const GridAnalysis& analysis) {
    std::vector<PlanePatch> patches;
    patches.reserve(analysis.cells.size());
    const int rows = analysis.binning.rows(), cols = analysis.binning.cols();
    const bool binned = rows * cols == static_cast<int>(analysis.cells.size()) && rows == analysis.rows() &&
                        cols == analysis.cols();
    std::vector<Vector3d> scratch;
    for (std::size_t k = 0; k < analysis.cells.size(); ++k) {
        const CellResult& cell = analysis.cells[k];
        scratch.clear();
        if (binned && cell.has_plane)
            for (const std::uint32_t i : analysis.binning.cell(static_cast<int>(k) / cols, static_cast<int>(k) % cols))
                if (i < points.size()) scratch.push_back(points[i].cast<double>());
        patches.push_back(planePatch(scratch, cell));
    }
    return patches;
}

}  // namespace landsite
