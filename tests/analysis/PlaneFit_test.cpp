#include "landsite/analysis/PlaneFit.h"

#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "landsite/core/Units.h"

#include "TestClouds.h"

namespace landsite {
namespace {

using Eigen::Vector3d;
using test::PixelRect;

std::vector<Vector3d> coordinates(const Scene& scene) {
    std::vector<Vector3d> out;
    for (const Point& p : scene.points) out.emplace_back(p.x, p.y, p.z);
    return out;
}

// A 24 x 24 pixel patch of the plane tilted `tilt` from `up`, about 3 m from the camera.
Scene patch(const Vector3d& normal, double sigma_w, std::mt19937& rng, PixelRect rect = {300, 324, 220, 244}) {
    const test::Pinhole cam;
    Scene scene = test::emptyScene(cam);
    test::addPlane(scene, cam, normal, 3.0 * normal.z(), rect, sigma_w, rng);
    return scene;
}

const FitMethod kMethods[] = {FitMethod::Tls, FitMethod::Ols, FitMethod::Disparity};

class PlaneFitExact : public ::testing::TestWithParam<std::tuple<FitMethod, double, int>> {};

TEST_P(PlaneFitExact, RecoversTheSlopeOfANoiseFreePlane) {
    const auto [method, tilt, up_choice] = GetParam();
    const Vector3d ups[] = {Vector3d(0, 0, 1), Vector3d(0, -1, 1).normalized(), Vector3d(0.2, -0.5, 1).normalized()};
    const Vector3d up = ups[up_choice];
    std::mt19937 rng(1);
    for (const double azimuth : {0.0, 70.0, 200.0}) {
        const Vector3d truth = test::tiltedNormal(up, tilt, azimuth);
        const Scene scene = patch(truth, 0.0, rng);
        const auto fit = fitPlane(scene.points, std::vector<std::uint32_t>{}, method, up);
        EXPECT_FALSE(fit) << "no indices, no plane";
        std::vector<std::uint32_t> all(scene.points.size());
        for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<std::uint32_t>(k);
        const auto plane = fitPlane(scene.points, all, method, up);
        ASSERT_TRUE(plane) << toString(method);
        EXPECT_NEAR(slopeDegrees(plane->normal, up), tilt, 0.01) << toString(method) << " azimuth " << azimuth;
        EXPECT_LT(angleBetweenDegrees(plane->normal, truth), 0.01);
        EXPECT_NEAR(plane->normal.norm(), 1.0, 1e-12);
        EXPECT_GE(plane->normal.dot(up), 0.0);
        EXPECT_EQ(plane->points, static_cast<int>(scene.points.size()));
        for (const Point& p : scene.points)
            ASSERT_NEAR(plane->normal.dot(Vector3d(p.x, p.y, p.z)) - plane->offset, 0.0, 1e-5);
    }
}

INSTANTIATE_TEST_SUITE_P(MethodsTiltsUps, PlaneFitExact,
                         ::testing::Combine(::testing::ValuesIn(kMethods), ::testing::Values(0.0, 5.0, 17.0, 35.0),
                                            ::testing::Values(0, 1, 2)));

TEST(PlaneFit, OlsNormalIsMinusAMinusBOne) {
    // z = 0.2 x + 0.1 y + 3: the thesis took <A, B, C> = <0.2, 0.1, 3> as the normal.
    std::vector<Vector3d> points;
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 5; ++b) {
            const double x = 0.05 * a, y = 0.04 * b;
            points.emplace_back(x, y, 0.2 * x + 0.1 * y + 3.0);
        }
    const Vector3d up(0, 0, 1);
    for (FitMethod method : kMethods) {
        const auto fit = fitPlane(points, method, up);
        ASSERT_TRUE(fit);
        EXPECT_LT(angleBetweenDegrees(fit->normal, Vector3d(-0.2, -0.1, 1.0).normalized()), 1e-6) << toString(method);
        EXPECT_NEAR(fit->centroid.x(), 0.125, 1e-12);
        EXPECT_NEAR(fit->centroid.y(), 0.08, 1e-12);
    }
}

TEST(PlaneFit, RefusesTooFewDegenerateOrInvalidPoints) {
    const Vector3d up(0, 0, 1);
    std::vector<Vector3d> three = {{0, 0, 3}, {1, 0, 3}, {0, 1, 3}};
    std::vector<Vector3d> line, behind, nan;
    for (int k = 0; k < 20; ++k) {
        line.emplace_back(0.01 * k, 0.02 * k, 3.0 + 0.001 * k);
        behind.emplace_back(0.01 * (k % 5), 0.01 * (k / 5), k == 7 ? -1.0 : 3.0);
        nan.emplace_back(0.01 * (k % 5), 0.01 * (k / 5), 3.0);
    }
    nan[3].x() = std::numeric_limits<double>::quiet_NaN();
    for (FitMethod method : kMethods) {
        EXPECT_FALSE(fitPlane(three, method, up)) << toString(method);
        EXPECT_FALSE(fitPlane(line, method, up)) << toString(method);
        EXPECT_FALSE(fitPlane(nan, method, up)) << toString(method);
    }
    // Only the disparity fit needs the camera to see the points.
    EXPECT_FALSE(fitPlane(behind, FitMethod::Disparity, up));
    EXPECT_TRUE(fitPlane(behind, FitMethod::Tls, up));
}

TEST(PlaneFit, OlsCannotFitAPlaneParallelToUp) {
    // The wall x = 0.5 stands along up = y: z' = A x' + B y' has no solution, TLS finds it.
    const Vector3d up(0, 1, 0);
    std::vector<Vector3d> wall;
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) wall.emplace_back(0.5, 0.1 * a, 3.0 + 0.1 * b);
    EXPECT_FALSE(fitPlane(wall, FitMethod::Ols, up));
    const auto tls = fitPlane(wall, FitMethod::Tls, up);
    ASSERT_TRUE(tls);
    EXPECT_NEAR(slopeDegrees(tls->normal, up), 90.0, 1e-6);
    EXPECT_NEAR(std::abs(tls->offset), 0.5, 1e-9);
    // The floor y = 1 seen with the same up is level for every method.
    std::vector<Vector3d> floor;
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) floor.emplace_back(0.1 * a, 1.0, 3.0 + 0.1 * b);
    for (FitMethod method : {FitMethod::Tls, FitMethod::Ols}) {
        const auto fit = fitPlane(floor, method, up);
        ASSERT_TRUE(fit);
        EXPECT_NEAR(slopeDegrees(fit->normal, up), 0.0, 1e-6);
        EXPECT_NEAR(fit->offset, 1.0, 1e-9);
    }
}

struct SlopeSpread {
    double spread_deg = 0;      // standard deviation of the fitted slopes
    double rms_deg = 0;         // RMS of the fitted slopes about zero
    double mean_sigma_deg = 0;  // mean of the fits' own slope_sigma
};

SlopeSpread spreadOverTrials(FitMethod method, const Vector3d& up, const Vector3d& truth, double sigma_w, int trials) {
    std::mt19937 rng(1234);
    double sum = 0, sum2 = 0, sigma = 0;
    for (int t = 0; t < trials; ++t) {
        const std::vector<Vector3d> points = coordinates(patch(truth, sigma_w, rng));
        const auto fit = fitPlane(points, method, up);
        EXPECT_TRUE(fit);
        if (!fit) continue;
        // The covariance of a unit vector has no component along it.
        EXPECT_LT((fit->normal_cov * fit->normal).norm(), 1e-9 * std::max(1e-30, fit->normal_cov.norm()) + 1e-18);
        const double s = slopeDegrees(fit->normal, up);
        sum += s;
        sum2 += s * s;
        sigma += slopeSigmaDegrees(*fit, up);
    }
    SlopeSpread out;
    const double mean = sum / trials;
    out.spread_deg = std::sqrt(std::max(0.0, sum2 / trials - mean * mean));
    out.rms_deg = std::sqrt(sum2 / trials);
    out.mean_sigma_deg = sigma / trials;
    return out;
}

class PlaneFitNoise : public ::testing::TestWithParam<FitMethod> {};

TEST_P(PlaneFitNoise, SlopeSigmaMatchesTheSpreadOfSlopes) {
    // 576 points at 3 m; sigma_w = 2e-4 / m is 1.8 mm of depth noise, a slope spread near 0.5 deg.
    const Vector3d up = Vector3d(0, -0.3, 1).normalized();
    const Vector3d truth = test::tiltedNormal(up, 15.0, 40.0);
    const SlopeSpread s = spreadOverTrials(GetParam(), up, truth, 2e-4, 300);
    EXPECT_GT(s.spread_deg, 0.05);
    EXPECT_NEAR(s.spread_deg / s.mean_sigma_deg, 1.0, 0.3)
        << toString(GetParam()) << ": spread " << s.spread_deg << " sigma " << s.mean_sigma_deg;
}

TEST_P(PlaneFitNoise, AtZeroSlopeSigmaIsTheRmsAngularError) {
    const Vector3d up(0, 0, 1);
    const SlopeSpread s = spreadOverTrials(GetParam(), up, up, 2e-4, 300);
    EXPECT_NEAR(s.rms_deg / s.mean_sigma_deg, 1.0, 0.3)
        << toString(GetParam()) << ": rms " << s.rms_deg << " sigma " << s.mean_sigma_deg;
}

INSTANTIATE_TEST_SUITE_P(Methods, PlaneFitNoise, ::testing::ValuesIn(kMethods));

TEST(PlaneFit, AnglesAreExactNearZeroAndNinety) {
    EXPECT_NEAR(angleBetweenDegrees(Vector3d(1, 0, 0), Vector3d(0, 1, 0)), 90.0, 1e-12);
    EXPECT_NEAR(angleBetweenDegrees(Vector3d(1, 0, 0), Vector3d(-1, 0, 0)), 180.0, 1e-12);
    const double tiny = 1e-7;  // radians; acos(cos(1e-7)) would come back as 0
    EXPECT_NEAR(angleBetweenDegrees(Vector3d(0, 0, 1), Vector3d(std::sin(tiny), 0, std::cos(tiny))),
                degrees(tiny), 1e-15);
    EXPECT_NEAR(slopeDegrees(test::tiltedNormal(Vector3d(0, 0, 1), 25.0, 10.0), Vector3d(0, 0, 1)), 25.0, 1e-12);
}

}  // namespace
}  // namespace landsite
