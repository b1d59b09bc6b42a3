#include "landsite/analysis/PlaneFit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// A point set whose second spread is below this fraction of its first (as a ratio of eigenvalues
// of the scatter, i.e. an aspect ratio of about 3e-5) is a line: float coordinates of a line
// scatter at about 1e-11 of its length squared.
constexpr double kDegenerateRatio = 1e-9;

// Mean and scatter (sum of outer products about the mean) of a set of 3-vectors in one pass.
// Sums are taken about the first vector, which lies inside the set, so that the subtraction of
// the mean loses no more than a few bits however far the set is from the origin.
struct Moments {
    int n = 0;
    Vector3d mean = Vector3d::Zero();
    Matrix3d scatter = Matrix3d::Zero();
};

template <class Get>
Moments momentsOf(int n, Get get) {
    Moments m;
    m.n = n;
    const Vector3d shift = get(0);
    double sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    for (int k = 0; k < n; ++k) {
        const Vector3d p = get(k);
        const double x = p.x() - shift.x(), y = p.y() - shift.y(), z = p.z() - shift.z();
        sx += x;
        sy += y;
        sz += z;
        sxx += x * x;
        sxy += x * y;
        sxz += x * z;
        syy += y * y;
        syz += y * z;
        szz += z * z;
    }
    const double inv = 1.0 / n;
    const Vector3d s(sx, sy, sz);
    m.mean = shift + s * inv;
    m.scatter << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
    m.scatter -= s * s.transpose() * inv;
    return m;
}

// Covariance of p / |p| given the covariance of p: the Jacobian of the normalisation is
// (I - n n^T) / |p|.
Matrix3d unitVectorCovariance(const Vector3d& p, const Matrix3d& p_cov) {
    const double length = p.norm();
    const Vector3d n = p / length;
    const Matrix3d jacobian = (Matrix3d::Identity() - n * n.transpose()) / length;
    return jacobian * p_cov * jacobian.transpose();
}

// Solves the centred regression t = a s1 + b s2 from the scatter of (s1, s2, t). Returns false when
// (s1, s2) are (nearly) collinear. `rss` is the residual sum of squares.
bool regress(const Matrix3d& scatter, Vector2d& coefficients, Matrix2d& design_inverse, double& rss) {
    const Matrix2d design = scatter.topLeftCorner<2, 2>();
    const double trace = design.trace();
    const double det = design.determinant();
    if (!(trace > 0) || det <= kDegenerateRatio * trace * trace) return false;
    design_inverse = design.inverse();
    coefficients = design_inverse * scatter.block<2, 1>(0, 2);
    rss = std::max(0.0, scatter(2, 2) - coefficients.dot(scatter.block<2, 1>(0, 2)));
    return true;
}

// An orthonormal frame whose third row is `up`: rows e1, e2, up.
Matrix3d frameWithUpAsZ(const Vector3d& up) {
    const Vector3d helper = std::abs(up.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    const Vector3d e1 = up.cross(helper).normalized();
    const Vector3d e2 = up.cross(e1);
    Matrix3d rotation;
    rotation.row(0) = e1;
    rotation.row(1) = e2;
    rotation.row(2) = up;
    return rotation;
}

std::optional<PlaneFit> fitTls(const Moments& m, const Vector3d& up) {
    // The closed form for 3 x 3 (a third of the iterative solver's time): its error in the smallest
    // eigenvalue is a rounding of the largest, so the normal of a planar set, whose two smaller
    // eigenvalues are far apart, comes out to rounding.
    Eigen::SelfAdjointEigenSolver<Matrix3d> solver;
    solver.computeDirect(m.scatter);
    if (solver.info() != Eigen::Success) return std::nullopt;
    const Vector3d lambda = solver.eigenvalues();  // ascending
    if (!(lambda(2) > 0) || lambda(1) <= kDegenerateRatio * lambda(2)) return std::nullopt;
    PlaneFit fit;
    fit.normal = solver.eigenvectors().col(0);
    if (fit.normal.dot(up) < 0) fit.normal = -fit.normal;
    fit.centroid = m.mean;
    fit.offset = fit.normal.dot(m.mean);
    // First-order perturbation of the smallest eigenvector: the normal tips towards e_k with
    // variance sigma^2 / (lambda_k - lambda_0), sigma^2 the residual variance.
    const double sigma2 = std::max(0.0, lambda(0)) / (m.n - 3);
    fit.normal_cov = Matrix3d::Zero();
    for (int k = 1; k < 3; ++k) {
        const Vector3d e = solver.eigenvectors().col(k);
        fit.normal_cov += e * e.transpose() * (sigma2 / (lambda(k) - lambda(0)));
    }
    return fit;
}

std::optional<PlaneFit> fitOls(const Moments& m, const Vector3d& up) {
    // Eq. 16 in a frame where `up` is z, on centred coordinates: z' = A x' + B y' (+ C = 0 at the
    // centroid). The thesis took <A, B, C> as the normal; the normal of z = Ax + By + C is
    // (-A, -B, 1) / norm.
    const Matrix3d rotation = frameWithUpAsZ(up);
    const Matrix3d scatter = rotation * m.scatter * rotation.transpose();
    Vector2d ab;
    Matrix2d design_inverse;
    double rss = 0;
    if (!regress(scatter, ab, design_inverse, rss)) return std::nullopt;
    const Vector3d p(-ab.x(), -ab.y(), 1.0);
    Matrix3d p_cov = Matrix3d::Zero();
    p_cov.topLeftCorner<2, 2>() = design_inverse * (rss / (m.n - 3));
    PlaneFit fit;
    fit.normal = rotation.transpose() * p.normalized();  // p . up' = 1 > 0: already oriented
    fit.centroid = m.mean;
    fit.offset = fit.normal.dot(m.mean);
    fit.normal_cov = rotation.transpose() * unitVectorCovariance(p, p_cov) * rotation;
    return fit;
}

std::optional<PlaneFit> fitDisparity(std::span<const Vector3d> points, const Vector3d& up) {
    // n . X = h is exactly 1/z = (n_x/h) x/z + (n_y/h) y/z + n_z/h: regress w = 1/z on u = x/z,
    // v = y/z. For stereo, u and v are the pixel's ray (no noise) and w is proportional to the
    // disparity, whose noise is the same everywhere: this is the fit whose least squares is right.
    const int n = static_cast<int>(points.size());
    if (!(points[0].z() > 0)) return std::nullopt;
    // One pass for the moments of (u, v, w) and the mean of the points themselves, both about
    // their first point (see momentsOf).
    const Vector3d shift_xyz = points[0];
    const Vector3d shift_uvw(points[0].x() / points[0].z(), points[0].y() / points[0].z(), 1.0 / points[0].z());
    double sx = 0, sy = 0, sz = 0;
    double su = 0, sv = 0, sw = 0, suu = 0, suv = 0, suw = 0, svv = 0, svw = 0, sww = 0;
    bool visible = true;
    for (const Vector3d& p : points) {
        visible &= p.z() > 0;  // a point behind the camera (or NaN) was not seen by it
        const double w = 1.0 / p.z();
        const double u = p.x() * w - shift_uvw.x(), v = p.y() * w - shift_uvw.y(), dw = w - shift_uvw.z();
        sx += p.x() - shift_xyz.x();
        sy += p.y() - shift_xyz.y();
        sz += p.z() - shift_xyz.z();
        su += u;
        sv += v;
        sw += dw;
        suu += u * u;
        suv += u * v;
        suw += u * dw;
        svv += v * v;
        svw += v * dw;
        sww += dw * dw;
    }
    if (!visible) return std::nullopt;
    const double inv = 1.0 / n;
    const Vector3d s_uvw(su, sv, sw);
    Moments m;
    m.n = n;
    m.mean = shift_uvw + s_uvw * inv;
    m.scatter << suu, suv, suw, suv, svv, svw, suw, svw, sww;
    m.scatter -= s_uvw * s_uvw.transpose() * inv;

    Vector2d ab;
    Matrix2d design_inverse;
    double rss = 0;
    if (!regress(m.scatter, ab, design_inverse, rss)) return std::nullopt;
    // p = (a, b, c) with c = w_mean - a u_mean - b v_mean. In the centred parameters (a, b, w_mean)
    // the covariance is block diagonal: sigma^2 (S^-1, 1/n); G maps them to (a, b, c).
    const Vector3d p(ab.x(), ab.y(), m.mean.z() - ab.x() * m.mean.x() - ab.y() * m.mean.y());
    const double sigma2 = rss / (n - 3);
    Matrix3d centred_cov = Matrix3d::Zero();
    centred_cov.topLeftCorner<2, 2>() = design_inverse * sigma2;
    centred_cov(2, 2) = sigma2 / n;
    Matrix3d g = Matrix3d::Identity();
    g(2, 0) = -m.mean.x();
    g(2, 1) = -m.mean.y();
    const Matrix3d p_cov = g * centred_cov * g.transpose();

    const double length = p.norm();
    if (!(length > 0)) return std::nullopt;
    PlaneFit fit;
    fit.normal = p / length;  // p = n / h, so n . X = 1 / |p| on the plane
    fit.offset = 1.0 / length;
    if (fit.normal.dot(up) < 0) {
        fit.normal = -fit.normal;
        fit.offset = -fit.offset;
    }
    fit.centroid = shift_xyz + Vector3d(sx, sy, sz) * inv;
    fit.normal_cov = unitVectorCovariance(p, p_cov);
    return fit;
}

bool allFinite(const PlaneFit& fit) {
    return fit.normal.allFinite() && fit.normal_cov.allFinite() && std::isfinite(fit.offset) &&
           fit.centroid.allFinite();
}

}  // namespace

std::optional<PlaneFit> fitPlane(std::span<const Vector3d> points, FitMethod method, const Vector3d& up_in) {
    if (points.size() < 4) return std::nullopt;
    const double up_length = up_in.norm();
    if (!(up_length > 0)) return std::nullopt;
    const Vector3d up = up_in / up_length;
    const int n = static_cast<int>(points.size());
    auto moments = [&] { return momentsOf(n, [&](int k) { return points[static_cast<std::size_t>(k)]; }); };
    std::optional<PlaneFit> fit;
    switch (method) {
        case FitMethod::Tls: fit = fitTls(moments(), up); break;
        case FitMethod::Ols: fit = fitOls(moments(), up); break;
        case FitMethod::Disparity: fit = fitDisparity(points, up); break;
    }
    // NaN coordinates must not come out as a plane that a comparison then finds safe.
    if (!fit || !allFinite(*fit)) return std::nullopt;
    fit->points = n;
    return fit;
}

std::optional<PlaneFit> fitPlane(std::span<const Point> points, std::span<const std::uint32_t> indices,
                                 FitMethod method, const Vector3d& up) {
    std::vector<Vector3d> gathered;
    gathered.reserve(indices.size());
    for (const std::uint32_t k : indices) {
        const Point& p = points[k];
        gathered.emplace_back(p.x, p.y, p.z);
    }
    return fitPlane(std::span<const Vector3d>(gathered), method, up);
}

double angleBetweenDegrees(const Vector3d& a, const Vector3d& b) {
    // Both keep their precision near 0, where acos(a . b) loses half the digits; asin of the chord
    // is the cheaper of the two and exact for unit vectors up to 60 degrees.
    const double chord = (a - b).norm();
    if (chord < 1.0 && std::abs(a.squaredNorm() - 1.0) < 1e-12 && std::abs(b.squaredNorm() - 1.0) < 1e-12)
        return degrees(2.0 * std::asin(0.5 * chord));
    return degrees(std::atan2(a.cross(b).norm(), a.dot(b)));
}

double planeAngleDegrees(const Vector3d& a, const Vector3d& b) {
    const double angle = angleBetweenDegrees(a, b);
    return std::min(angle, 180.0 - angle);
}

double slopeDegrees(const Vector3d& normal, const Vector3d& up) { return angleBetweenDegrees(normal, up); }

double slopeSigmaDegrees(const PlaneFit& fit, const Vector3d& up_in) {
    const double up_norm2 = up_in.squaredNorm();
    const Vector3d up = std::abs(up_norm2 - 1.0) < 1e-12 ? up_in : Vector3d(up_in / std::sqrt(up_norm2));
    const double rms = std::sqrt(std::max(0.0, fit.normal_cov.trace()));
    const Vector3d tangent = up - up.dot(fit.normal) * fit.normal;  // the direction the slope grows
    const double sine = tangent.norm();  // sin(slope), slope in [0, 90] degrees
    // Within its own noise of level (sin(slope) <= rms, the same as slope <= rms to second
    // order) the direction of tilt is noise too: give the RMS angular error.
    if (sine <= rms || sine <= 1e-12) return degrees(rms);
    const Vector3d t = tangent / sine;
    return degrees(std::sqrt(std::max(0.0, t.dot(fit.normal_cov * t))));
}

}  // namespace landsite
