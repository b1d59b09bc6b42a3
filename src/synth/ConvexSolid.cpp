#include "landsite/synth/ConvexSolid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "landsite/core/Error.h"

namespace landsite::synth {

ConvexSolid::ConvexSolid(int object_id, std::vector<HalfSpace> planes,
                         std::optional<InfiniteCylinder> cylinder, std::vector<Eigen::Vector3d> hull)
    : object_id_(object_id), planes_(std::move(planes)), cylinder_(cylinder), hull_(std::move(hull)) {}

std::optional<RayHit> ConvexSolid::intersect(const Eigen::Vector3d& direction) const {
    return intersect(Eigen::Vector3d::Zero(), direction);
}

std::optional<RayHit> ConvexSolid::intersect(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double t_in = -kInf, t_out = kInf;
    Eigen::Vector3d n_in = Eigen::Vector3d::Zero();

    for (const HalfSpace& h : planes_) {
        const double along = h.normal.dot(direction);
        const double offset = h.offset - h.normal.dot(eye);  // of the plane from the eye
        if (std::abs(along) < 1e-15) {
            if (offset < 0.0) return std::nullopt;  // parallel and the eye outside it
            continue;
        }
        const double t = offset / along;
        if (along < 0.0) {
            if (t > t_in) {
                t_in = t;
                n_in = h.normal;
            }
        } else {
            t_out = std::min(t_out, t);
        }
        if (t_in > t_out) return std::nullopt;
    }

    if (cylinder_) {
        const InfiniteCylinder& c = *cylinder_;
        const Eigen::Vector3d w = eye - c.origin;  // the eye relative to the axis origin
        const Eigen::Vector3d d_across = direction - direction.dot(c.axis) * c.axis;
        const Eigen::Vector3d w_across = w - w.dot(c.axis) * c.axis;
        const double a = d_across.squaredNorm();
        const double b = d_across.dot(w_across);
        const double cc = w_across.squaredNorm() - c.radius * c.radius;
        if (a < 1e-18) {
            if (cc > 0.0) return std::nullopt;
        } else {
            const double disc = b * b - a * cc;
            if (disc < 0.0) return std::nullopt;
            const double root = std::sqrt(disc);
            const double t1 = (-b - root) / a, t2 = (-b + root) / a;
            if (t1 > t_in) {
                t_in = t1;
                n_in = (w_across + t1 * d_across).normalized();
            }
            t_out = std::min(t_out, t2);
        }
    }

    if (!(t_in > 1e-9) || t_in > t_out) return std::nullopt;
    return RayHit{t_in, n_in};
}

PixelRect ConvexSolid::pixelRect(const StereoCamera& camera) const {
    const PixelRect whole{0, camera.height - 1, 0, camera.width - 1};
    if (hull_.empty()) return whole;
    double i_min = std::numeric_limits<double>::infinity(), i_max = -i_min;
    double j_min = i_min, j_max = -i_min;
    for (const Eigen::Vector3d& p : hull_) {
        if (p.z() <= 1e-3) return whole;
        const double j = camera.cx + camera.focal_px * p.x() / p.z();
        const double i = camera.cy + camera.focal_px * p.y() / p.z();
        i_min = std::min(i_min, i);
        i_max = std::max(i_max, i);
        j_min = std::min(j_min, j);
        j_max = std::max(j_max, j);
    }
    auto clampRow = [&](double v) { return static_cast<int>(std::clamp(v, -1.0, double(camera.height))); };
    auto clampCol = [&](double v) { return static_cast<int>(std::clamp(v, -1.0, double(camera.width))); };
    return {clampRow(std::floor(i_min) - 1), clampRow(std::ceil(i_max) + 1),
            clampCol(std::floor(j_min) - 1), clampCol(std::ceil(j_max) + 1)};
}

void ConvexSolid::rotate(const Eigen::Matrix3d& r) {
    for (HalfSpace& p : planes_) p.normal = r * p.normal;  // n . x is unchanged for turned n and x
    if (cylinder_) {
        cylinder_->origin = r * cylinder_->origin;
        cylinder_->axis = r * cylinder_->axis;
    }
    for (Eigen::Vector3d& p : hull_) p = r * p;
}

ConvexSolid solidOf(const SceneObject& object) {
    const Eigen::Vector3d& c = object.centre;
    const Eigen::Vector3d a0 = object.axes.col(0), a1 = object.axes.col(1), a2 = object.axes.col(2);
    const Eigen::Vector3d half = 0.5 * object.size;
    std::vector<HalfSpace> planes;
    std::vector<Eigen::Vector3d> hull;
    // Footprints centred on c, between the ground (a2 . (X - c) = 0) and `top` above it.
    auto footprintHull = [&](double half_width, double top) {
        for (double u : {-1.0, 1.0})
            for (double v : {-1.0, 1.0})
                for (double h : {0.0, top}) hull.push_back(c + u * half.x() * a0 + v * half_width * a1 + h * a2);
    };
    if (object.shape == "plane") {
        planes.push_back(HalfSpace::through(a2, c));  // a2 is the ground's normal, out of it
        return ConvexSolid(object.id, std::move(planes));
    }
    if (object.shape == "box") {
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d a = object.axes.col(k);
            planes.push_back(HalfSpace::through(a, c + half[k] * a));
            planes.push_back(HalfSpace::through(-a, c - half[k] * a));
        }
        for (double u : {-1.0, 1.0})
            for (double v : {-1.0, 1.0})
                for (double w : {-1.0, 1.0}) hull.push_back(c + u * half.x() * a0 + v * half.y() * a1 + w * half.z() * a2);
        return ConvexSolid(object.id, std::move(planes), std::nullopt, std::move(hull));
    }
    if (object.shape == "wedge") {
        // The top rises along a0 from the ground at -length/2 to size.z at +length/2.
        const double length = object.size.x(), top = object.size.z();
        const Eigen::Vector3d top_normal = object.axes * Eigen::Vector3d(-top, 0, length).normalized();
        planes = {HalfSpace::through(top_normal, c - half.x() * a0), HalfSpace::through(-a2, c),
                  HalfSpace::through(a0, c + half.x() * a0),          HalfSpace::through(-a0, c - half.x() * a0),
                  HalfSpace::through(a1, c + half.y() * a1),          HalfSpace::through(-a1, c - half.y() * a1)};
        footprintHull(half.y(), top);
        return ConvexSolid(object.id, std::move(planes), std::nullopt, std::move(hull));
    }
    if (object.shape == "half_cylinder") {
        // Lying on its cut face along a0, of radius size.z.
        const double radius = object.size.z();
        planes = {HalfSpace::through(a0, c + half.x() * a0), HalfSpace::through(-a0, c - half.x() * a0),
                  HalfSpace::through(-a2, c)};
        footprintHull(radius, radius);
        return ConvexSolid(object.id, std::move(planes), InfiniteCylinder{c, a0, radius}, std::move(hull));
    }
    throw InputError("no solid for a '" + object.shape + "' (" + object.name + ")");
}

}  // namespace landsite::synth
