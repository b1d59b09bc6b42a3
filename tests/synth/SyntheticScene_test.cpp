#include "landsite/synth/SyntheticScene.h"

#include <cmath>
#include <cstring>
#include <set>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "landsite/core/Units.h"

#include "landsite/core/Error.h"

namespace landsite {
namespace {

constexpr double kThesisTilts[] = {0.0, 4.10, 13.07, 15.89, 21.29, 26.52};

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return degrees(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

SynthSpec preset(SynthSceneKind kind) {
    SynthSpec spec;
    spec.scene = kind;
    return spec;
}

SynthSpec noiseFree(SynthSceneKind kind) {
    SynthSpec spec = preset(kind);
    spec.noise_px = 0.0;
    return spec;
}

// The smallest-eigenvalue direction of the points' scatter: the plane they lie on.
Eigen::Vector3d planeNormal(const std::vector<Eigen::Vector3d>& pts) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    return eig.eigenvectors().col(0);
}

// Where a camera-frame point falls in the image.
std::pair<int, int> project(const StereoCamera& c, const Eigen::Vector3d& p) {
    return {static_cast<int>(std::lround(c.cy + c.focal_px * p.y() / p.z())),
            static_cast<int>(std::lround(c.cx + c.focal_px * p.x() / p.z()))};
}

TEST(SyntheticScene, CameraIsTheBumblebeeLikeDefault) {
    const SyntheticScene s = makeScene(SynthSpec{});
    EXPECT_EQ(s.scene.width(), 640);
    EXPECT_EQ(s.scene.height(), 480);
    EXPECT_DOUBLE_EQ(s.truth.camera.focal_px, 493.0);
    EXPECT_DOUBLE_EQ(s.truth.camera.baseline_m, 0.12);
    EXPECT_NEAR(s.truth.camera.horizontalFovDeg(), 66.0, 0.1);
    EXPECT_EQ(s.truth.labels.size(), 640u * 480u);
}

TEST(SyntheticScene, NoiseFreeGroundPointsLieAtTheHeight) {
    for (const double height : {2.44, 2.11, 1.42}) {
        SynthSpec spec = noiseFree(SynthSceneKind::Obstacles);
        spec.camera_height_m = height;
        const SyntheticScene s = makeScene(spec);
        const StereoCamera& c = s.truth.camera;
        int ground = 0;
        for (const Point& p : s.scene.points) {
            if (s.truth.label(p.i, p.j) != SurfaceLabel::Ground) continue;
            ++ground;
            ASSERT_NEAR(p.z, height, 1e-5) << "pixel " << p.i << "," << p.j;
            ASSERT_NEAR(p.x, (p.j - c.cx) * p.z / c.focal_px, 1e-5);
            ASSERT_NEAR(p.y, (p.i - c.cy) * p.z / c.focal_px, 1e-5);
        }
        EXPECT_GT(ground, 50000) << "height " << height;
    }
}

TEST(SyntheticScene, PalletTopHasTheAskedTilt) {
    for (const double tilt : kThesisTilts) {
        SynthSpec spec = noiseFree(SynthSceneKind::Pallet);
        spec.tilt_deg = tilt;
        const SyntheticScene s = makeScene(spec);
        const SceneObject* pallet = s.truth.findObject(SurfaceLabel::Pallet);
        ASSERT_NE(pallet, nullptr);
        EXPECT_NEAR(pallet->slope_deg, tilt, 1e-9);
        EXPECT_NEAR(angleDeg(pallet->top_normal, s.truth.up), tilt, 1e-6);

        // Every pallet pixel on the top sees the top normal, and the points there lie on a plane
        // of that tilt.
        std::vector<Eigen::Vector3d> top;
        for (const Point& p : s.scene.points) {
            if (s.truth.label(p.i, p.j) != SurfaceLabel::Pallet) continue;
            const Eigen::Vector3d n = s.truth.normals[s.truth.index(p.i, p.j)].cast<double>();
            if ((n - pallet->top_normal).norm() < 1e-6) top.emplace_back(p.x, p.y, p.z);
        }
        ASSERT_GT(top.size(), 20000u) << "tilt " << tilt;
        EXPECT_NEAR(std::min(angleDeg(planeNormal(top), s.truth.up), angleDeg(-planeNormal(top), s.truth.up)),
                    tilt, 1e-3)
            << "tilt " << tilt;
    }
}

TEST(SyntheticScene, PalletLowEdgeRestsOnTheGround) {
    SynthSpec spec = noiseFree(SynthSceneKind::Pallet);
    spec.tilt_deg = 21.29;
    const SyntheticScene s = makeScene(spec);
    const SceneObject& pallet = *s.truth.findObject(SurfaceLabel::Pallet);
    double lowest = 1e9, highest = -1e9;
    for (double u : {-0.5, 0.5})
        for (double v : {-0.5, 0.5})
            for (double w : {-0.5, 0.5}) {
                const Eigen::Vector3d corner = pallet.centre + pallet.axes * Eigen::Vector3d(u, v, w).cwiseProduct(pallet.size);
                lowest = std::min(lowest, s.truth.heightAboveGround(corner));
                highest = std::max(highest, s.truth.heightAboveGround(corner));
            }
    EXPECT_NEAR(lowest, 0.0, 1e-12);
    const double t = radians(21.29);
    EXPECT_NEAR(highest, 1.2 * std::sin(t) + 0.14 * std::cos(t), 1e-12);
    EXPECT_NEAR(pallet.height_m, highest, 1e-12);
}

TEST(SyntheticScene, LabelsAgreeWithGeometry) {
    const SyntheticScene s = makeScene(noiseFree(SynthSceneKind::Obstacles));
    const GroundTruth& t = s.truth;
    std::set<SurfaceLabel> seen;
    for (int i = 0; i < t.height(); ++i) {
        for (int j = 0; j < t.width(); ++j) {
            const std::size_t k = t.index(i, j);
            const int id = t.object_ids[k];
            ASSERT_GE(id, 0) << "every pixel sees the ground or an object at 2.44 m";
            const SceneObject& o = t.objects[static_cast<std::size_t>(id)];
            ASSERT_EQ(t.labels[k], o.label);  // no holes in this scene
            seen.insert(o.label);
            const Eigen::Vector3d p = t.point(i, j);
            const Eigen::Vector3d n = t.normals[k].cast<double>();
            ASSERT_NEAR(n.norm(), 1.0, 1e-6);
            ASSERT_LT(n.dot(t.camera.ray(i, j)), 0.0) << "a visible surface faces the camera";
            const double h = t.heightAboveGround(p);
            if (o.label == SurfaceLabel::Ground) {
                ASSERT_NEAR(h, 0.0, 1e-5);
            } else {
                ASSERT_GT(h, -1e-5);
                ASSERT_LT(h, o.height_m + 1e-5);
            }
            if (o.shape == "box") {
                // On the boundary of the box: inside every slab, on one of its faces, with that
                // face's normal.
                const Eigen::Vector3d q = o.axes.transpose() * (p - o.centre);
                bool on_face_with_its_normal = false;
                for (int a = 0; a < 3; ++a) {
                    ASSERT_LE(std::abs(q[a]), 0.5 * o.size[a] + 1e-5);
                    if (std::abs(std::abs(q[a]) - 0.5 * o.size[a]) < 1e-5 &&
                        std::abs(std::abs(n.dot(o.axes.col(a))) - 1.0) < 1e-6)
                        on_face_with_its_normal = true;
                }
                ASSERT_TRUE(on_face_with_its_normal) << o.name << " pixel " << i << "," << j;
            } else if (o.shape == "half_cylinder") {
                const Eigen::Vector3d q = o.axes.transpose() * (p - o.centre);
                const double r = std::hypot(q.y(), q.z());
                const bool on_curve = std::abs(r - o.size.z()) < 1e-5;
                const bool on_cap = std::abs(std::abs(q.x()) - 0.5 * o.size.x()) < 1e-5 && r <= o.size.z() + 1e-5;
                ASSERT_TRUE(on_curve || on_cap) << o.name << " pixel " << i << "," << j;
            } else if (o.shape == "wedge" && (n - o.top_normal).norm() < 1e-6) {
                // On the slope: height grows with the distance along the ramp.
                const double along = o.axes.col(0).dot(p - o.centre) + 0.5 * o.size.x();
                ASSERT_NEAR(h, along * std::tan(radians(o.slope_deg)), 1e-5);
            }
        }
    }
    for (SurfaceLabel l : {SurfaceLabel::Ground, SurfaceLabel::Box, SurfaceLabel::Barrel, SurfaceLabel::Ramp,
                           SurfaceLabel::Step, SurfaceLabel::Debris})
        EXPECT_TRUE(seen.count(l)) << toString(l);

    // Where the top centre of each box projects, the box is seen, at its top's depth.
    for (const SceneObject& o : t.objects) {
        if (o.label != SurfaceLabel::Box) continue;
        const Eigen::Vector3d top = o.centre + 0.5 * o.size.z() * o.axes.col(2);
        const auto [i, j] = project(t.camera, top);
        EXPECT_EQ(t.object_ids[t.index(i, j)], o.id) << o.name;
        EXPECT_NEAR(t.heightAboveGround(t.point(i, j)), o.height_m, 1e-5) << o.name;
    }
}

TEST(SyntheticScene, ObstacleFieldIsWhatTheBriefAsks) {
    const SyntheticScene s = makeScene(preset(SynthSceneKind::Obstacles));
    const GroundTruth& t = s.truth;
    const SceneObject* ramp = t.findObject(SurfaceLabel::Ramp);
    ASSERT_NE(ramp, nullptr);
    EXPECT_GT(ramp->slope_deg, 25.0);
    const SceneObject* step = t.findObject(SurfaceLabel::Step);
    ASSERT_NE(step, nullptr);
    EXPECT_GE(step->height_m, 0.10);
    ASSERT_GE(t.clear_areas.size(), 2u);
    // Every pixel whose true point lies in a clear area sees flat ground.
    int inside = 0;
    for (int i = 0; i < t.height(); ++i)
        for (int j = 0; j < t.width(); ++j) {
            const Eigen::Vector3d p = t.point(i, j);
            for (const ClearArea& a : t.clear_areas) {
                if (!a.contains(p.x(), p.y())) continue;
                ++inside;
                ASSERT_EQ(t.label(i, j), SurfaceLabel::Ground) << a.name << " pixel " << i << "," << j;
            }
        }
    EXPECT_GT(inside, 40000);
}

TEST(SyntheticScene, AboutAThirdOfThePixelsHaveNoPoint) {
    for (SynthSceneKind kind : {SynthSceneKind::Pallet, SynthSceneKind::Obstacles}) {
        for (std::uint64_t seed : {1u, 2u}) {
            SynthSpec spec;
            spec.scene = kind;
            spec.seed = seed;
            const SyntheticScene s = makeScene(spec);
            const double missing = 1.0 - double(s.scene.points.size()) / (640.0 * 480.0);
            EXPECT_NEAR(missing, 1.0 / 3.0, 0.03) << toString(kind) << " seed " << seed;
        }
    }
}

TEST(SyntheticScene, DepthLimitIsHonoured) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Holes;
    spec.camera_height_m = 4.9;  // depth sigma 6 cm: a good share of the points fall past 5 m
    const SyntheticScene near_limit = makeScene(spec);
    ASSERT_FALSE(near_limit.scene.points.empty());
    for (const Point& p : near_limit.scene.points) ASSERT_LT(p.z, 5.0f);
    SynthSpec quiet = spec;
    quiet.noise_px = 0.0;
    // The ground is at z = 4.9 everywhere, inside the limit; noise pushes about 5 % of it over.
    EXPECT_LT(near_limit.scene.points.size(), makeScene(quiet).scene.points.size() * 0.99);

    spec.camera_height_m = 5.5;  // the whole ground is past the limit
    const SyntheticScene far = makeScene(spec);
    EXPECT_TRUE(far.scene.points.empty());
    for (SurfaceLabel l : far.truth.labels) ASSERT_EQ(l, SurfaceLabel::None);
    EXPECT_EQ(far.scene.width(), 640);  // the image is still there

    // A smaller limit cuts the ground but keeps the tops of the objects closer than it.
    SynthSpec cut = noiseFree(SynthSceneKind::Obstacles);
    cut.max_depth_m = 2.3;
    const SyntheticScene c = makeScene(cut);
    ASSERT_FALSE(c.scene.points.empty());
    for (const Point& p : c.scene.points) {
        ASSERT_LT(p.z, 2.3f);
        ASSERT_NE(c.truth.label(p.i, p.j), SurfaceLabel::Ground);
    }
}

TEST(SyntheticScene, LargeSceneHasExactlyTheAskedPoints) {
    for (const std::int64_t n : {68110, 95994, 120612, 214971}) {
        SynthSpec spec;
        spec.scene = SynthSceneKind::Large;
        spec.points = n;
        const SyntheticScene s = makeScene(spec);
        EXPECT_EQ(static_cast<std::int64_t>(s.scene.points.size()), n);
        EXPECT_EQ(s.scene.width(), 640);
        EXPECT_EQ(s.scene.height(), 480);
        std::set<std::pair<int, int>> pixels;
        for (const Point& p : s.scene.points) pixels.insert({p.i, p.j});
        EXPECT_EQ(static_cast<std::int64_t>(pixels.size()), n) << "one point per pixel";
    }
}

TEST(SyntheticScene, LargeSceneGrowsTheImageAtFourToThree) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Large;
    spec.points = 400000;
    const SyntheticScene s = makeScene(spec);
    EXPECT_EQ(s.scene.points.size(), 400000u);
    EXPECT_GT(s.scene.width(), 640);
    EXPECT_EQ(s.scene.width() * 3, s.scene.height() * 4);
    EXPECT_EQ(s.truth.spec.width, s.scene.width());
    // The same field of view: f grows with the width.
    EXPECT_NEAR(s.truth.camera.horizontalFovDeg(), 66.0, 0.1);
    // The grown image is barely bigger than needed.
    EXPECT_LT(double(s.scene.width()) * s.scene.height(), 400000.0 / 0.9 * 1.1);
}

TEST(SyntheticScene, TooManyPointsForAnExplicitSizeIsAnOptionsError) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Large;
    spec.points = 400000;
    spec.width = 640;
    spec.height = 480;
    EXPECT_THROW(makeScene(spec), OptionsError);
}

TEST(SyntheticScene, SameSeedGivesTheSameScene) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    spec.seed = 42;
    const SyntheticScene a = makeScene(spec), b = makeScene(spec);
    ASSERT_EQ(a.scene.points.size(), b.scene.points.size());
    for (std::size_t k = 0; k < a.scene.points.size(); ++k)
        ASSERT_EQ(std::memcmp(&a.scene.points[k], &b.scene.points[k], sizeof(Point)), 0) << k;
    EXPECT_EQ(a.scene.image.rgb, b.scene.image.rgb);
    EXPECT_EQ(a.truth.labels, b.truth.labels);

    spec.seed = 43;
    const SyntheticScene c = makeScene(spec);
    bool differs = c.scene.points.size() != a.scene.points.size();
    for (std::size_t k = 0; !differs && k < a.scene.points.size(); ++k) differs = a.scene.points[k].z != c.scene.points[k].z;
    EXPECT_TRUE(differs);
    EXPECT_NE(a.scene.image.rgb, c.scene.image.rgb);
}

TEST(SyntheticScene, NoiseLiesAlongTheRaysAndGrowsWithDepthSquared) {
    for (const double height : {1.42, 2.44}) {
        SynthSpec spec;
        spec.scene = SynthSceneKind::Holes;
        spec.camera_height_m = height;
        spec.noise_px = 0.15;
        const SyntheticScene s = makeScene(spec);
        const StereoCamera& c = s.truth.camera;
        const double fb = c.focal_px * c.baseline_m;
        double sum = 0, sum2 = 0;
        int n = 0;
        for (const Point& p : s.scene.points) {
            // Still on the pixel's ray.
            ASSERT_NEAR(p.x / p.z, (p.j - c.cx) / c.focal_px, 1e-6);
            ASSERT_NEAR(p.y / p.z, (p.i - c.cy) / c.focal_px, 1e-6);
            // The disparity is kept in 1/256 px.
            ASSERT_NEAR(p.d, fb / p.z * kDisparityUnitsPerPixel, 1.0);
            const double e = p.z - s.truth.depth[s.truth.index(p.i, p.j)];
            sum += e;
            sum2 += e * e;
            ++n;
        }
        const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
        const double expected = height * height * spec.noise_px / fb;  // dz = z^2 dd / (f B)
        EXPECT_NEAR(sd, expected, 0.03 * expected) << "height " << height;
        EXPECT_LT(std::abs(mean), 0.1 * expected);
    }
}

TEST(SyntheticScene, PointsCarryTheirPixelsColour) {
    const SyntheticScene s = makeScene(SynthSpec{});
    for (const Point& p : s.scene.points) {
        const std::size_t k = s.scene.image.sampleIndex(p.i, p.j);
        ASSERT_EQ(p.r, s.scene.image.rgb[k]);
        ASSERT_EQ(p.g, s.scene.image.rgb[k + 1]);
        ASSERT_EQ(p.b, s.scene.image.rgb[k + 2]);
    }
    // Wood is redder than grass.
    const auto [i, j] = project(s.truth.camera, s.truth.findObject(SurfaceLabel::Pallet)->centre);
    const std::size_t k = s.scene.image.sampleIndex(i, j);
    EXPECT_GT(s.scene.image.rgb[k], s.scene.image.rgb[k + 2] + 30);
}

TEST(SyntheticScene, HolesHaveNoPoints) {
    const SyntheticScene s = makeScene(preset(SynthSceneKind::Holes));
    const GroundTruth& t = s.truth;
    ASSERT_GE(t.holes.size(), 3u);
    std::size_t hole_pixels = 0;
    for (SurfaceLabel l : t.labels) hole_pixels += l == SurfaceLabel::Hole;
    double area = 0;
    for (const HoleRegion& h : t.holes) area += kPi * std::pow(h.radius * t.width(), 2);
    EXPECT_NEAR(double(hole_pixels), area, 0.02 * area);
    for (const Point& p : s.scene.points) ASSERT_NE(t.label(p.i, p.j), SurfaceLabel::Hole);
    // A hole still knows the ground under it.
    const HoleRegion& h = t.holes.front();
    const int i = static_cast<int>(h.v * t.height()), j = static_cast<int>(h.u * t.width());
    EXPECT_EQ(t.label(i, j), SurfaceLabel::Hole);
    EXPECT_EQ(t.surfaceLabel(i, j), SurfaceLabel::Ground);
    EXPECT_NEAR(t.depth[t.index(i, j)], 2.44, 1e-5);

    // Holes on request in another scene.
    SynthSpec spec;
    spec.holes.push_back({0.1, 0.1, 0.05});
    const SyntheticScene with_hole = makeScene(spec);
    EXPECT_EQ(with_hole.truth.label(48, 64), SurfaceLabel::Hole);
}

TEST(SyntheticScene, TiltedGroundHasTheAskedSlope) {
    SynthSpec spec = noiseFree(SynthSceneKind::Holes);
    spec.ground_tilt_deg = 12.0;
    spec.ground_tilt_axis_deg = 30.0;
    const SyntheticScene s = makeScene(spec);
    EXPECT_NEAR(angleDeg(s.truth.ground_normal, s.truth.up), 12.0, 1e-9);
    std::vector<Eigen::Vector3d> pts;
    for (const Point& p : s.scene.points) pts.emplace_back(p.x, p.y, p.z);
    const Eigen::Vector3d n = planeNormal(pts);
    EXPECT_NEAR(std::min(angleDeg(n, s.truth.up), angleDeg(-n, s.truth.up)), 12.0, 1e-3);
    // The plane still passes under the camera at the height.
    EXPECT_NEAR(s.truth.depth[s.truth.index(240, 320)], 2.44, 0.01);
}

// A pitched camera sees the same level ground: every noise-free ground point lies on the plane
// up . p = -H of the turned vertical, and the vertical turns by the pitch about the camera's x.
TEST(SyntheticScene, APitchedCameraSeesLevelGroundUnderTheTurnedVertical) {
    for (const double pitch : {40.0, 80.0}) {
        SynthSpec spec = noiseFree(SynthSceneKind::Overhang);
        spec.camera_pitch_deg = pitch;
        spec.max_depth_m = 20.0;
        const SyntheticScene s = makeScene(spec);
        const Eigen::Vector3d up = s.truth.up;
        EXPECT_NEAR(angleDeg(up, Eigen::Vector3d(0, 0, -1)), pitch, 1e-9);
        EXPECT_NEAR(up.x(), 0.0, 1e-12);
        EXPECT_LT(up.y(), 0.0);  // the image's top is toward the sky
        int ground = 0;
        for (const Point& p : s.scene.points) {
            if (s.truth.label(p.i, p.j) != SurfaceLabel::Ground) continue;
            ++ground;
            ASSERT_NEAR(s.truth.heightAboveGround(Eigen::Vector3d(p.x, p.y, p.z)), 0.0, 1e-4);
        }
        EXPECT_GT(ground, 30000) << pitch;
    }
}

// The table's top stands 0.68 to 0.72 m above open ground that the oblique camera sees under it.
TEST(SyntheticScene, TheOverhangsTableTopStandsOverGroundSeenUnderIt) {
    SynthSpec spec = noiseFree(SynthSceneKind::Overhang);
    spec.camera_pitch_deg = 45.0;
    spec.max_depth_m = 10.0;
    const SyntheticScene s = makeScene(spec);
    const SceneObject* top = nullptr;
    for (const SceneObject& o : s.truth.objects)
        if (o.name == "table top") top = &o;
    ASSERT_NE(top, nullptr);
    EXPECT_NEAR(top->height_m, 0.72, 1e-6);
    // Ground points whose horizontal position lies within the top's footprint: seen under it.
    const Eigen::Vector3d up = s.truth.up;
    int under = 0, on_top = 0;
    for (const Point& p : s.scene.points) {
        const Eigen::Vector3d x(p.x, p.y, p.z);
        const Eigen::Vector3d rel = x - top->centre;
        const Eigen::Vector3d flat = rel - up.dot(rel) * up;  // along the ground
        if (std::abs(flat.dot(top->axes.col(0))) > 0.6 || std::abs(flat.dot(top->axes.col(1))) > 0.35) continue;
        const double h = s.truth.heightAboveGround(x);
        under += s.truth.label(p.i, p.j) == SurfaceLabel::Ground && h < 0.01;
        on_top += h > 0.67;
    }
    EXPECT_GT(under, 500);
    EXPECT_GT(on_top, 500);
}

// The road: level ground between 0.15 m kerbs, cars standing on it, nothing beyond the depth limit.
TEST(SyntheticScene, TheRoadHasKerbsCarsAndADepthLimit) {
    SynthSpec spec = noiseFree(SynthSceneKind::Road);
    spec.camera_height_m = 1.6;
    spec.camera_pitch_deg = 80.0;
    spec.baseline_m = 0.54;
    spec.max_depth_m = 20.0;
    const SyntheticScene s = makeScene(spec);
    int kerb = 0, car = 0;
    for (const Point& p : s.scene.points) {
        ASSERT_LT(p.z, 20.0f);
        const int id = s.truth.object_ids[s.truth.index(p.i, p.j)];
        ASSERT_GE(id, 0);
        const SceneObject& o = s.truth.objects[static_cast<std::size_t>(id)];
        const double h = s.truth.heightAboveGround(Eigen::Vector3d(p.x, p.y, p.z));
        if (o.name == "kerb") {
            ++kerb;
            EXPECT_LE(h, 0.15 + 1e-4);
        } else if (o.name == "parked car" || o.name == "car ahead") {
            ++car;
            EXPECT_LE(h, 1.45 + 1e-4);
        }
    }
    EXPECT_GT(kerb, 100);
    EXPECT_GT(car, 1000);
    // The sky: the image's top rows see nothing.
    for (int j = 0; j < s.truth.width(); j += 40) EXPECT_EQ(s.truth.object_ids[s.truth.index(0, j)], -1);
}

}  // namespace
}  // namespace landsite
