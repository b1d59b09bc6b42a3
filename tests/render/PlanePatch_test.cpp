#include "PlanePatch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace landsite {
namespace {

using Eigen::Vector3d;

// A cell with the plane through `on_plane` of unit normal `normal`, and corners on that plane
// `spread` metres out along two in-plane directions: what a plane nearly parallel to the rays
// gave when its corners came from the cell's corner rays.
CellResult cellWithPlane(const Vector3d& normal, const Vector3d& on_plane, double spread) {
    CellResult cell;
    cell.has_plane = true;
    cell.normal = normal.normalized();
    cell.centroid = on_plane;
    const Vector3d a = cell.normal.unitOrthogonal(), b = cell.normal.cross(a);
    cell.corners = {Vector3d(on_plane - spread * a - spread * b), Vector3d(on_plane + spread * a - spread * b),
                    Vector3d(on_plane + spread * a + spread * b), Vector3d(on_plane - spread * a + spread * b)};
    return cell;
}

struct Box {
    Vector3d lo = Vector3d::Constant(INFINITY), hi = Vector3d::Constant(-INFINITY);
};
Box boundsOf(const std::vector<Vector3d>& points) {
    Box box;
    for (const Vector3d& p : points) {
        box.lo = box.lo.cwiseMin(p);
        box.hi = box.hi.cwiseMax(p);
    }
    return box;
}

::testing::AssertionResult insideBox(const PatchQuad& quad, const Box& box, double epsilon) {
    for (const Vector3d& c : quad)
        if ((c.array() < box.lo.array() - epsilon).any() || (c.array() > box.hi.array() + epsilon).any())
            return ::testing::AssertionFailure() << "corner (" << c.transpose() << ") outside ("
                                                 << box.lo.transpose() << ") .. (" << box.hi.transpose() << ")";
    return ::testing::AssertionSuccess();
}

double areaOf(const PatchQuad& q) { return (q[1] - q[0]).cross(q[3] - q[0]).norm(); }

// The points of a level 0.3 m square 2 m below a camera looking straight down, 11 x 11 of them.
std::vector<Vector3d> levelSquare() {
    std::vector<Vector3d> points;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) points.emplace_back(-0.15 + 0.03 * j, -0.15 + 0.03 * i, 2.0);
    return points;
}

TEST(PlanePatch, ALevelCellsPatchIsItsPointsSquareAlongTheImageAxes) {
    const std::vector<Vector3d> points = levelSquare();
    const PlanePatch patch = planePatch(points, cellWithPlane({0, 0, -1}, {0, 0, 2}, 5.0));
    ASSERT_EQ(patch.size(), 1u);
    // The square itself, corners in the image's order (x0,y0) (x1,y0) (x1,y1) (x0,y1).
    const PatchQuad& q = patch[0];
    EXPECT_TRUE(q[0].isApprox(Vector3d(-0.15, -0.15, 2), 1e-9)) << q[0].transpose();
    EXPECT_TRUE(q[1].isApprox(Vector3d(0.15, -0.15, 2), 1e-9)) << q[1].transpose();
    EXPECT_TRUE(q[2].isApprox(Vector3d(0.15, 0.15, 2), 1e-9)) << q[2].transpose();
    EXPECT_TRUE(q[3].isApprox(Vector3d(-0.15, 0.15, 2), 1e-9)) << q[3].transpose();
}

// A wall seen edge-on: a cell's points on the plane x = 0.5, which holds the rays to them, from
// 2 to 3 m deep and 0.1 m high. Its patch is the points' strip, not the plane out to the corners.
TEST(PlanePatch, AWallSeenEdgeOnGetsNoMoreThanItsPointsExtent) {
    std::vector<Vector3d> points;
    for (int i = 0; i <= 10; ++i)
        for (int k = 0; k <= 20; ++k) points.emplace_back(0.5, -0.05 + 0.01 * i, 2.0 + 0.05 * k);
    const PlanePatch patch = planePatch(points, cellWithPlane({1, 0, 0}, {0.5, 0, 2.5}, 40.0));
    ASSERT_EQ(patch.size(), 1u);
    EXPECT_TRUE(insideBox(patch[0], boundsOf(points), 1e-9));
    EXPECT_NEAR(areaOf(patch[0]), 1.0 * 0.1, 1e-9);
}

// A cell across a table's edge: 0.1 m of the table top 2 m away and 0.1 m of the floor 4 m away
// along the same rays, its plane through both. Nothing lies between them, so nothing is drawn
// there: one quad over each run of points, each within that run's own box.
TEST(PlanePatch, ACellAcrossADepthJumpIsDrawnOverEachRunOfItsPointsNotTheGap) {
    std::vector<Vector3d> near_run, far_run;
    for (int i = 0; i <= 10; ++i)
        for (int k = 0; k <= 10; ++k) {
            near_run.emplace_back(0.5, -0.05 + 0.01 * i, 2.0 + 0.01 * k);
            far_run.emplace_back(0.5, -0.05 + 0.01 * i, 4.0 + 0.01 * k);
        }
    std::vector<Vector3d> points = near_run;
    points.insert(points.end(), far_run.begin(), far_run.end());
    const PlanePatch patch = planePatch(points, cellWithPlane({1, 0, 0}, {0.5, 0, 3.0}, 40.0));
    ASSERT_EQ(patch.size(), 2u);
    const bool near_first = patch[0][0].z() < 3.0;
    EXPECT_TRUE(insideBox(patch[near_first ? 0 : 1], boundsOf(near_run), 1e-9));
    EXPECT_TRUE(insideBox(patch[near_first ? 1 : 0], boundsOf(far_run), 1e-9));
    EXPECT_NEAR(areaOf(patch[0]) + areaOf(patch[1]), 2 * 0.1 * 0.1, 1e-9);
}

// A few stray points between the runs (flying pixels at the edge) make no quad of their own.
TEST(PlanePatch, AFewStrayPointsInTheGapMakeNoQuad) {
    std::vector<Vector3d> points;
    for (int i = 0; i <= 10; ++i)
        for (int k = 0; k <= 10; ++k) {
            points.emplace_back(0.5, -0.05 + 0.01 * i, 2.0 + 0.01 * k);
            points.emplace_back(0.5, -0.05 + 0.01 * i, 4.0 + 0.01 * k);
        }
    for (int k = 0; k < 5; ++k) points.emplace_back(0.5, 0.0, 2.5 + 0.3 * k);  // 2 % of them, 0.3 m apart
    const PlanePatch patch = planePatch(points, cellWithPlane({1, 0, 0}, {0.5, 0, 3.0}, 40.0));
    ASSERT_EQ(patch.size(), 2u);
    for (const PatchQuad& quad : patch)
        for (const Vector3d& c : quad) EXPECT_TRUE(c.z() < 2.1 + 1e-9 || c.z() > 4.0 - 1e-9) << c.transpose();
}

// A cell across a table's edge seen obliquely, the edge at 45 degrees in the image: its points
// run along a slant of its plane, so the rectangle along the image axes would be the square of
// that slant, 50 times the points' strip. The patch follows the slant and holds every point.
TEST(PlanePatch, PointsAlongASlantGetARectangleAlongTheSlant) {
    std::vector<Vector3d> points;
    const Vector3d along = Vector3d(1, 1, 0).normalized(), across = Vector3d(-1, 1, 0).normalized();
    for (int k = 0; k <= 200; ++k)
        for (int i = 0; i <= 2; ++i) points.push_back(Vector3d(0, 0, 2) + 0.01 * k * along + 0.01 * i * across);
    const PlanePatch patch = planePatch(points, cellWithPlane({0, 0, -1}, points[300], 40.0));
    ASSERT_EQ(patch.size(), 1u);
    const PatchQuad& q = patch[0];
    EXPECT_TRUE(insideBox(q, boundsOf(points), 1e-9));
    EXPECT_NEAR(areaOf(q), 2.0 * 0.02, 1e-9);  // 2 m along the slant, 0.02 m across
    // Every point lies on the patch: within its edges in the plane.
    const Vector3d u = (q[1] - q[0]).normalized(), v = (q[3] - q[0]).normalized();
    const double lu = (q[1] - q[0]).norm(), lv = (q[3] - q[0]).norm();
    for (const Vector3d& p : points) {
        EXPECT_GE(u.dot(p - q[0]), -1e-9);
        EXPECT_LE(u.dot(p - q[0]), lu + 1e-9);
        EXPECT_GE(v.dot(p - q[0]), -1e-9);
        EXPECT_LE(v.dot(p - q[0]), lv + 1e-9);
    }
}

TEST(PlanePatch, ACellWithoutAPlaneOrPointsKeepsItsCorners) {
    CellResult cell = cellWithPlane({0, 0, -1}, {0, 0, 2}, 1.0);
    EXPECT_EQ(planePatch({}, cell), PlanePatch{cell.corners});
    cell.has_plane = false;
    const std::vector<Vector3d> points = levelSquare();
    EXPECT_EQ(planePatch(points, cell), PlanePatch{cell.corners});
}

// planePatches takes each cell's points from the analysis's binning. A 60 x 20 pixel view (f = 60
// px) of a table top 1 m away over its left half and the floor 3 m away over its right, a 1 x 3
// grid: the middle cell straddles the edge, and its plane, through both, nearly holds its rays.
// Every quad lies within its cell's points, and none spans the 2 m between the table and floor.
TEST(PlanePatch, EveryCellsPatchLiesWithinItsOwnPointsFromTheBinning) {
    Scene scene;
    scene.image = Image(60, 20);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 60; ++j) {
            const double u = (j + 0.5 - 30.0) / 60.0, v = (i + 0.5 - 10.0) / 60.0;
            const double z = j < 30 ? 1.0 : 3.0;
            Point p;
            p.x = static_cast<float>(u * z);
            p.y = static_cast<float>(v * z);
            p.z = static_cast<float>(z);
            p.i = i;
            p.j = j;
            scene.points.push_back(p);
        }
    AnalysisOptions options;
    options.rows = 1;
    options.cols = 3;
    options.threads = 1;
    const GridAnalysis analysis = analyzeScene(scene, options);
    ASSERT_TRUE(analysis.cells[1].has_plane);
    std::vector<Eigen::Vector3f> positions;
    for (const Point& p : scene.points) positions.emplace_back(p.x, p.y, p.z);
    const std::vector<PlanePatch> patches = planePatches(positions, analysis);
    ASSERT_EQ(patches.size(), 3u);
    for (int c = 0; c < 3; ++c) {
        std::vector<Vector3d> own;
        for (const Point& p : scene.points)
            if (p.j * 3 / 60 == c) own.emplace_back(p.x, p.y, p.z);
        const Box box = boundsOf(own);
        // The points' distances to their plane are the slack: none for the flat cells, the two
        // depths' for the one across the edge (its plane passes between them).
        const double slack = analysis.cells[static_cast<std::size_t>(c)].max_residual_m + 1e-6;
        ASSERT_FALSE(patches[static_cast<std::size_t>(c)].empty()) << "cell " << c;
        for (const PatchQuad& quad : patches[static_cast<std::size_t>(c)]) {
            EXPECT_TRUE(insideBox(quad, box, slack)) << "cell " << c;
            double lo = INFINITY, hi = -INFINITY;
            for (const Vector3d& corner : quad) {
                lo = std::min(lo, corner.z());
                hi = std::max(hi, corner.z());
            }
            EXPECT_LT(hi - lo, 0.5) << "cell " << c << ": a quad from z " << lo << " to " << hi;
        }
    }
    EXPECT_EQ(patches[1].size(), 2u) << "the cell across the edge: one quad on the table, one on the floor";
}

}  // namespace
}  // namespace landsite
