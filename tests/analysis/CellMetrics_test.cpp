#include "landsite/analysis/CellMetrics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "TestClouds.h"

namespace landsite {
namespace {

using Eigen::Vector3d;

// The plane z = 3 (normal (0,0,1)) carrying a 0.4 m x 0.3 m grid of points, each lifted by dz(k).
template <class Lift>
std::vector<Vector3d> liftedGrid(Lift dz) {
    std::vector<Vector3d> points;
    int k = 0;
    for (int a = 0; a <= 40; ++a)
        for (int b = 0; b <= 30; ++b, ++k) points.emplace_back(-0.1 + 0.01 * a, 0.2 + 0.01 * b, 3.0 + dz(k));
    return points;
}

PlaneFit flatPlane() {
    PlaneFit plane;
    plane.normal = Vector3d(0, 0, 1);
    plane.offset = 3.0;
    plane.centroid = Vector3d(0.1, 0.35, 3.0);
    plane.normal_cov.setZero();
    return plane;
}

TEST(CellMetrics, ExactPlaneHasNoResidualAndNoKurtosis) {
    const auto points = liftedGrid([](int) { return 0.0; });
    const CellMetrics m = measureCell(points, flatPlane());
    EXPECT_NEAR(m.rms_m, 0.0, 1e-12);
    EXPECT_NEAR(m.max_residual_m, 0.0, 1e-12);
    EXPECT_FALSE(m.kurtosis);
    EXPECT_NEAR(m.size_m.x(), 0.4, 1e-12);
    EXPECT_NEAR(m.size_m.y(), 0.3, 1e-12);
    const Vector3d expected[4] = {{-0.1, 0.2, 3.0}, {0.3, 0.2, 3.0}, {0.3, 0.5, 3.0}, {-0.1, 0.5, 3.0}};
    for (int k = 0; k < 4; ++k) EXPECT_LT((m.corners[k] - expected[k]).norm(), 1e-12) << "corner " << k;
}

TEST(CellMetrics, TwoValuedResidualsHaveKurtosisMinusTwo) {
    // +-1 cm about a mean of 2 mm: kurtosis is taken about the mean, RMS and max about the plane.
    const int count = 41 * 31;
    const auto points = liftedGrid([](int k) { return 0.002 + (k % 2 ? 0.01 : -0.01); });
    const CellMetrics m = measureCell(points, flatPlane());
    ASSERT_TRUE(m.kurtosis);
    // An odd count: one more -1 than +1, so the two-point distribution is not quite symmetric.
    const double p = 0.5 - 0.5 / count;
    const double exact = 1.0 / (p * (1 - p)) - 6.0;  // excess kurtosis of a Bernoulli(p)
    EXPECT_NEAR(*m.kurtosis, exact, 1e-9);
    EXPECT_NEAR(*m.kurtosis, -2.0, 1e-3);
    EXPECT_NEAR(m.max_residual_m, 0.012, 1e-12);
    EXPECT_NEAR(m.rms_m, std::sqrt(0.01 * 0.01 + 0.002 * 0.002 - 2 * 0.002 * 0.01 / count), 1e-9);
}

TEST(CellMetrics, UniformResidualsAndASpike) {
    const auto uniform = liftedGrid([](int k) { return 0.02 * ((k % 101) / 100.0 - 0.5); });
    const CellMetrics u = measureCell(uniform, flatPlane());
    ASSERT_TRUE(u.kurtosis);
    EXPECT_NEAR(*u.kurtosis, -1.2, 0.02);
    EXPECT_NEAR(u.max_residual_m, 0.01, 1e-12);

    // One point of 1271 standing 20 cm proud, the rest 1 mm rough: an obstacle's spike.
    const auto spiky = liftedGrid([](int k) { return k == 600 ? 0.2 : (k % 2 ? 0.001 : -0.001); });
    const CellMetrics s = measureCell(spiky, flatPlane());
    ASSERT_TRUE(s.kurtosis);
    EXPECT_GT(*s.kurtosis, 500.0);
    EXPECT_NEAR(s.max_residual_m, 0.2, 1e-12);
}

TEST(CellMetrics, SizeIsMeasuredInTheTiltedPlane) {
    // A 0.5 m x 0.2 m rectangle on a plane tilted 30 degrees about the camera's x axis.
    const Vector3d n = Vector3d(0, -std::sin(radians(30)), std::cos(radians(30)));
    const PlaneAxes axes = planeAxes(n);
    EXPECT_NEAR(axes.x.dot(Vector3d::UnitX()), 1.0, 1e-12);
    EXPECT_NEAR(axes.y.dot(n), 0.0, 1e-12);
    EXPECT_GT(axes.y.y(), 0.0);
    const Vector3d origin = 2.5 * n;
    std::vector<Vector3d> points;
    for (int a = 0; a <= 10; ++a)
        for (int b = 0; b <= 10; ++b) points.push_back(origin + 0.05 * a * axes.x + 0.02 * b * axes.y);
    PlaneFit plane;
    plane.normal = n;
    plane.offset = 2.5;
    plane.centroid = origin + 0.25 * axes.x + 0.1 * axes.y;
    const CellMetrics m = measureCell(points, plane);
    EXPECT_NEAR(m.size_m.x(), 0.5, 1e-12);
    EXPECT_NEAR(m.size_m.y(), 0.2, 1e-12);
    EXPECT_LT((m.corners[0] - origin).norm(), 1e-12);
    EXPECT_LT((m.corners[2] - (origin + 0.5 * axes.x + 0.2 * axes.y)).norm(), 1e-12);
    for (const Vector3d& corner : m.corners) EXPECT_NEAR(n.dot(corner), 2.5, 1e-12);
}

TEST(CellMetrics, AxesOfAPlaneSeenEdgeOnAlongX) {
    const PlaneAxes axes = planeAxes(Vector3d(1, 0, 0));
    EXPECT_NEAR(axes.x.norm(), 1.0, 1e-12);
    EXPECT_NEAR(axes.y.norm(), 1.0, 1e-12);
    EXPECT_NEAR(axes.x.dot(axes.y), 0.0, 1e-12);
    EXPECT_NEAR(axes.x.x(), 0.0, 1e-12);
    EXPECT_NEAR(axes.y.y(), 1.0, 1e-12);
}

// windowedMaxResidual: the roughness that the verdict judges must ignore pixel noise and keep
// anything that covers neighbouring pixels.


// A 21 x 16 pixel cell of level ground at z = 2.44 m, 1 cm pixels, two thirds of the pixels with
// a point, depth noise `sigma`, and `bump(row, col)` added to z.
struct Cell {
    std::vector<Vector3d> points;
    std::vector<std::array<int, 2>> pixels;
    PlaneFit plane;
    static constexpr int kWidth = 21, kHeight = 16;

    template <class Bump>
    Cell(double sigma, unsigned seed, Bump bump) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> noise(0.0, sigma);
        std::uniform_real_distribution<double> keep(0.0, 1.0);
        for (int r = 0; r < kHeight; ++r)
            for (int c = 0; c < kWidth; ++c) {
                if (keep(rng) > 2.0 / 3.0) continue;
                points.emplace_back(0.01 * c, 0.01 * r, 2.44 - bump(r, c) + noise(rng));
                pixels.push_back({r, c});
            }
        plane.normal = Vector3d(0, 0, 1);
        plane.offset = 2.44;
        plane.centroid = Vector3d(0.1, 0.08, 2.44);
        plane.points = static_cast<int>(points.size());
    }
    double roughness() const {
        RoughnessScratch scratch;
        return windowedMaxResidual(points, pixels, kWidth, kHeight, plane, scratch);
    }
    double rawMax() const {
        double m = 0;
        for (const auto& p : points) m = std::max(m, std::abs(p.z() - 2.44));
        return m;
    }
};

auto flat = [](int, int) { return 0.0; };

TEST(CellRoughness, NoiseAloneStaysWellUnderTheDefaultLimit) {
    // The thesis's depth noise at 2.44 m: the raw largest residual nears the 0.05 m limit, the
    // windowed one does not.
    double worst_raw = 0, worst = 0;
    for (unsigned seed = 1; seed <= 50; ++seed) {
        const Cell cell(0.015, seed, flat);
        worst_raw = std::max(worst_raw, cell.rawMax());
        worst = std::max(worst, cell.roughness());
    }
    EXPECT_GT(worst_raw, 0.045);
    EXPECT_LT(worst, 0.035);
}

TEST(CellRoughness, ASingleWildPointIsNotAnObstacle) {
    Cell cell(0.0, 3, flat);
    cell.points[100].z() -= 0.12;
    EXPECT_LT(cell.roughness(), 0.12 / 3 + 1e-9);
    EXPECT_GT(cell.roughness(), 0.0);
}

TEST(CellRoughness, AnObstacleThreePixelsAcrossKeepsItsHeight) {
    // A 6 cm tall block 3 x 3 pixels wide, under noise.
    const Cell cell(0.015, 7, [](int r, int c) { return (r >= 6 && r < 9 && c >= 9 && c < 12) ? 0.06 : 0.0; });
    EXPECT_GT(cell.roughness(), 0.05);
}

TEST(CellRoughness, AStepAcrossTheCellIsFound) {
    // The right half 8 cm higher; the plane is fitted through the middle (as a fit would).
    Cell cell(0.0, 11, [](int, int c) { return c >= 10 ? 0.08 : 0.0; });
    cell.plane.offset = 2.40;  // halfway
    EXPECT_NEAR(cell.roughness(), 0.04, 1e-6);
}

TEST(CellRoughness, EmptyCellHasNoRoughness) {
    RoughnessScratch scratch;
    PlaneFit plane;
    plane.normal = Vector3d(0, 0, 1);
    EXPECT_EQ(windowedMaxResidual({}, {}, 5, 5, plane, scratch), 0.0);
}

}  // namespace
}  // namespace landsite
