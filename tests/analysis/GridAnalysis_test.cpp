#include "landsite/analysis/GridAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "TestClouds.h"
#include "landsite/analysis/CellVerdict.h"
#include "landsite/analysis/PlaneFit.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

using Eigen::Vector3d;
using test::PixelRect;

const test::Pinhole kCam;
const PixelRect kWholeImage{0, 640, 0, 480};

// Level ground 3 m below a camera looking straight down (the thesis's set-up).
Scene groundScene(double sigma_w, unsigned seed = 1) {
    std::mt19937 rng(seed);
    Scene scene = test::emptyScene(kCam);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0, kWholeImage, sigma_w, rng);
    return scene;
}

// 12 x 16 cells of 40 x 40 pixels, 1600 points each.
AnalysisOptions coarse() {
    AnalysisOptions o;
    o.rows = 12;
    o.cols = 16;
    o.threads = 1;
    return o;
}

// Removes the points of pixel rectangle `rect` except those `keep` accepts.
template <class Keep>
void thin(Scene& scene, PixelRect rect, Keep keep) {
    std::erase_if(scene.points, [&](const Point& p) {
        const bool inside = p.j >= rect.x0 && p.j < rect.x1 && p.i >= rect.y0 && p.i < rect.y1;
        return inside && !keep(p);
    });
}

TEST(GridAnalysis, LevelGroundIsSafeEverywhere) {
    const Scene scene = groundScene(1e-4);  // 0.9 mm of depth noise
    const GridAnalysis a = analyzeScene(scene, coarse());
    ASSERT_EQ(a.cells.size(), 12u * 16u);
    EXPECT_EQ(a.count(Verdict::Safe), 12 * 16);
    EXPECT_EQ(a.count(Verdict::Unsafe) + a.count(Verdict::Unknown), 0);
    double kurtosis_sum = 0;
    for (const CellResult& c : a.cells) {
        EXPECT_EQ(c.reasons, 0u);
        EXPECT_EQ(c.points, 1600);
        EXPECT_EQ(c.pixels.x1 - c.pixels.x0, 40);
        EXPECT_EQ(c.pixels.x0, 40 * c.col);
        EXPECT_LT(c.slope_deg, 0.5);
        EXPECT_GT(c.slope_sigma_deg, 0.0);
        EXPECT_LT(c.slope_sigma_deg, 0.5);
        ASSERT_TRUE(c.neighbor_deg);
        EXPECT_LT(*c.neighbor_deg, 0.5);
        EXPECT_NEAR(c.rms_m, 9e-4, 2e-4);
        ASSERT_TRUE(c.kurtosis);
        EXPECT_NEAR(*c.kurtosis, 0.0, 1.0);
        kurtosis_sum += *c.kurtosis;
        // 40 pixels at 3 m and f = 500 are 0.24 m; the points span 39 of them.
        EXPECT_NEAR(c.size_m.x(), 0.234, 0.005);
        EXPECT_NEAR(c.size_m.y(), 0.234, 0.005);
        EXPECT_NEAR(c.centroid.z(), 3.0, 0.01);
        for (const Vector3d& corner : c.corners) EXPECT_NEAR(corner.z(), 3.0, 0.01);
    }
    // Gaussian noise: each cell's kurtosis scatters by sqrt(24 / 1600) = 0.12, their mean by 0.01.
    EXPECT_NEAR(kurtosis_sum / a.cells.size(), 0.0, 0.05);
    // The ground 3 m below, seen straight down.
    ASSERT_TRUE(a.ground.valid);
    EXPECT_NEAR(a.ground.camera_height_m, 3.0, 0.01);
    EXPECT_LT(a.ground.camera_tilt_deg, 0.5);
    EXPECT_TRUE(a.ground.up.isApprox(Vector3d(0, 0, -1), 1e-9));  // the given vertical, toward the camera
    ASSERT_TRUE(a.estimated_ground.valid);
    EXPECT_LT(a.estimated_ground.camera_tilt_deg, 0.1);
    ASSERT_TRUE(a.camera.valid);
    EXPECT_NEAR(a.camera.fx, 500.0, 0.5);
    ASSERT_FALSE(a.sites.empty());
    // The point below the camera, the image centre: 1.44 m (240 pixels at 3 m) from the top and
    // bottom of the view, to within a raster pixel (a third of a cell, 0.08 m).
    const LandingSite& best = a.sites.front();
    EXPECT_LT(best.ground.norm(), 0.08);
    EXPECT_TRUE(best.row == 5 || best.row == 6);
    EXPECT_TRUE(best.col == 7 || best.col == 8);
    EXPECT_NEAR(best.clearance_m, 1.44, 0.08);
    EXPECT_NEAR(best.centroid.z(), 3.0, 0.01);
    EXPECT_LE(a.sites.size(), static_cast<std::size_t>(a.options.max_sites));
}

TEST(GridAnalysis, ABoxEdgeIsTooRough) {
    Scene scene = test::emptyScene(kCam);
    std::mt19937 rng(2);
    const PixelRect box{250, 390, 190, 290};  // straddles columns 6 and 9, rows 4 and 7
    for (int i = 0; i < 480; ++i)
        for (int j = 0; j < 640; ++j) {
            const bool on_box = j >= box.x0 && j < box.x1 && i >= box.y0 && i < box.y1;
            test::addPlane(scene, kCam, Vector3d(0, 0, 1), on_box ? 2.6 : 3.0, {j, j + 1, i, i + 1}, 1e-4, rng);
        }
    const GridAnalysis a = analyzeScene(scene, coarse());
    for (const CellResult& c : a.cells) {
        const bool rim_row = (c.row == 4 || c.row == 7) && c.col >= 6 && c.col <= 9;
        const bool rim_col = (c.col == 6 || c.col == 9) && c.row >= 4 && c.row <= 7;
        const bool far = c.row < 3 || c.row > 8 || c.col < 5 || c.col > 10;
        if (rim_row || rim_col) {
            EXPECT_EQ(c.verdict, Verdict::Unsafe) << c.row << "," << c.col;
            EXPECT_TRUE(c.reasons & kTooRough) << c.row << "," << c.col;
            EXPECT_GT(c.max_residual_m, a.options.max_residual_m);
        }
        if (far) {
            EXPECT_EQ(c.verdict, Verdict::Safe) << c.row << "," << c.col;
        }
    }
    // The box stands 0.4 m high: an obstruction, and no site comes within radius + margin of it.
    // Its footprint on the ground at 3 m: x in [-0.42, 0.42], y in [-0.3, 0.3].
    for (const LandingSite& s : a.sites) {
        EXPECT_TRUE(s.row < 3 || s.row > 8 || s.col < 5 || s.col > 10) << "site " << s.row << "," << s.col;
        const double dx = std::max(0.0, std::abs(s.ground.x()) - 0.42), dy = std::max(0.0, std::abs(s.ground.y()) - 0.3);
        EXPECT_GE(std::hypot(dx, dy), a.options.vehicle_radius_m + a.options.margin_m - 0.1)
            << "site at " << s.ground.transpose();
    }
    EXPECT_TRUE(a.cell(5, 7).obstruction || a.cell(4, 7).obstruction);
}

// Level ground 3 m below with the right half raised by `rise`: the edge falls between columns 7
// and 8, so no cell straddles it and only the step between their planes shows it.
Scene raisedHalf(double rise) {
    Scene scene = test::emptyScene(kCam);
    std::mt19937 rng(4);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0, {0, 320, 0, 480}, 1e-4, rng);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0 - rise, {320, 640, 0, 480}, 1e-4, rng);
    return scene;
}

TEST(GridAnalysis, AStepBetweenCellsIsAStepAndATallOneAnObstruction) {
    const GridAnalysis low = analyzeScene(raisedHalf(0.08), coarse());
    for (const CellResult& c : low.cells) {
        const bool edge = c.col == 7 || c.col == 8;
        EXPECT_EQ(c.verdict, edge ? Verdict::Unsafe : Verdict::Safe) << c.row << "," << c.col;
        EXPECT_EQ(c.reasons, edge ? static_cast<std::uint32_t>(kStep) : 0u) << c.row << "," << c.col;
        EXPECT_NEAR(c.step_m, edge ? 0.08 : 0.0, 0.005) << c.row << "," << c.col;
        EXPECT_FALSE(c.obstruction);  // 0.08 m is under max_obstacle (0.10)
    }
    const GridAnalysis tall = analyzeScene(raisedHalf(0.15), coarse());
    for (const CellResult& c : tall.cells) {
        // Only the higher side of the edge stands above its surroundings.
        EXPECT_EQ(c.obstruction, c.col == 8) << c.row << "," << c.col;
        EXPECT_NEAR(c.obstacle_height_m, c.col == 8 ? 0.15 : 0.0, 0.01) << c.row << "," << c.col;
    }
    // The thesis's criteria see two level planes and call every cell safe.
    AnalysisOptions thesis = coarse();
    thesis.criteria = Criteria::Thesis;
    EXPECT_EQ(analyzeScene(raisedHalf(0.15), thesis).count(Verdict::Safe), 12 * 16);
}

TEST(GridAnalysis, KurtosisIsATestOnlyWhenAsked) {
    Scene scene = groundScene(1e-4);
    AnalysisOptions o = coarse();
    const GridAnalysis a = analyzeScene(scene, o);
    std::vector<CellResult> cells = a.cells;
    cells[3 * 16 + 4].kurtosis = 6.0;  // a spiky cell
    judgeCells(cells, o);
    EXPECT_EQ(cells[3 * 16 + 4].verdict, Verdict::Safe);
    o.max_kurtosis = 3.0;
    judgeCells(cells, o);
    EXPECT_EQ(cells[3 * 16 + 4].verdict, Verdict::Unsafe);
    EXPECT_EQ(cells[3 * 16 + 4].reasons, static_cast<std::uint32_t>(kKurtosis));
    EXPECT_EQ(std::count_if(cells.begin(), cells.end(), [](const CellResult& c) { return c.verdict == Verdict::Safe; }),
              12 * 16 - 1);
    o.criteria = Criteria::Thesis;  // which never had it
    judgeCells(cells, o);
    EXPECT_EQ(cells[3 * 16 + 4].verdict, Verdict::Safe);
}

// Level ground filling the view of a camera 3 m away along the ground's normal, tilted `tilt_deg`
// off it: the ground's normal in the camera frame is `n`.
Scene tiltedGround(double tilt_deg, unsigned seed, Vector3d& n) {
    std::mt19937 rng(seed);
    Scene scene = test::emptyScene(kCam);
    n = test::tiltedNormal(Vector3d(0, 0, 1), tilt_deg, 0.0);
    test::addPlane(scene, kCam, n, 3.0 * n.z(), kWholeImage, 1e-4, rng);
    return scene;
}

TEST(GridAnalysis, AutoUpJudgesAgainstTheGroundPlane) {
    // Ground tilted 30 degrees to the camera: too steep against the optical axis, level against
    // the ground it finds.
    Vector3d n;
    const Scene scene = tiltedGround(30.0, 5, n);
    AnalysisOptions o = coarse();
    EXPECT_EQ(analyzeScene(scene, o).count(Verdict::Safe), 0);
    o.up_auto = true;
    const GridAnalysis a = analyzeScene(scene, o);
    EXPECT_EQ(a.count(Verdict::Safe), 12 * 16);
    EXPECT_NEAR(a.ground.camera_tilt_deg, 30.0, 0.1);
    EXPECT_LT(std::acos(std::min(1.0, std::abs(a.options.up.dot(n)))), 0.002);
    EXPECT_FALSE(a.sites.empty());
}

// Issue 9: the vertical is said. With the default vertical, ground seen 57 degrees off is all too
// steep and the analysis says why; under --up auto a ground leaning past --max-tilt is flagged.
TEST(GridAnalysis, WarningsSayWhatTheVerticalIs) {
    Vector3d n;
    const Scene scene = tiltedGround(57.0, 9, n);
    AnalysisOptions o = coarse();
    const GridAnalysis given = analyzeScene(scene, o);
    EXPECT_EQ(given.count(Verdict::Safe), 0);
    ASSERT_FALSE(given.warnings.empty());
    EXPECT_NE(given.warnings.front().find("try --up auto"), std::string::npos) << given.warnings.front();
    o.up_auto = true;
    const GridAnalysis level = analyzeScene(scene, o);
    for (const std::string& w : level.warnings) EXPECT_EQ(w.find("--up auto"), std::string::npos) << w;
    EXPECT_NEAR(level.ground.camera_tilt_deg, 57.0, 0.5);
    EXPECT_GT(level.ground_support, 0.9);
    o.max_tilt_deg = 45.0;
    const GridAnalysis flagged = analyzeScene(scene, o);
    ASSERT_FALSE(flagged.warnings.empty());
    EXPECT_NE(flagged.warnings.front().find("over --max-tilt 45"), std::string::npos) << flagged.warnings.front();
}

TEST(GridAnalysis, SteepGroundIsTooSteep) {
    std::mt19937 rng(3);
    Scene scene = test::emptyScene(kCam);
    const Vector3d n = test::tiltedNormal(Vector3d(0, 0, 1), 40.0, 90.0);
    test::addPlane(scene, kCam, n, 3.0 * n.z(), kWholeImage, 1e-4, rng);
    for (FitMethod method : {FitMethod::Tls, FitMethod::Ols, FitMethod::Disparity}) {
        AnalysisOptions o = coarse();
        o.fit = method;
        const GridAnalysis a = analyzeScene(scene, o);
        EXPECT_EQ(a.count(Verdict::Unsafe), 12 * 16) << toString(method);
        for (const CellResult& c : a.cells) {
            EXPECT_NEAR(c.slope_deg, 40.0, 0.3) << toString(method);
            EXPECT_EQ(c.reasons, static_cast<std::uint32_t>(kTooSteep));
        }
        EXPECT_TRUE(a.sites.empty());
    }
}

TEST(GridAnalysis, FewPointsAreNeverSafe) {
    Scene scene = groundScene(0.0);  // exact: nothing but the count can fail these cells
    AnalysisOptions o = coarse();
    int kept = 0;
    // Cell (3, 4) keeps min_points - 1 points spread over it.
    thin(scene, {160, 200, 120, 160},
         [&](const Point& p) { return (p.i - 120) % 8 == 0 && (p.j - 160) % 8 == 0 && kept++ < o.min_points - 1; });
    thin(scene, {400, 440, 320, 360}, [](const Point&) { return false; });                      // cell (8, 10)
    thin(scene, {0, 40, 0, 40}, [](const Point& p) { return p.i == 0 && p.j < 4; });             // cell (0, 0)
    const GridAnalysis a = analyzeScene(scene, o);
    const CellResult& sparse = a.cell(3, 4);
    EXPECT_EQ(sparse.points, o.min_points - 1);
    EXPECT_TRUE(sparse.has_plane);
    EXPECT_LT(sparse.slope_deg, 0.01);
    EXPECT_EQ(sparse.verdict, Verdict::Unknown);
    EXPECT_EQ(sparse.reasons, static_cast<std::uint32_t>(kTooFewPoints));
    const CellResult& empty = a.cell(8, 10);
    EXPECT_EQ(empty.points, 0);
    EXPECT_FALSE(empty.has_plane);
    EXPECT_EQ(empty.verdict, Verdict::Unknown);
    EXPECT_EQ(empty.reasons, static_cast<std::uint32_t>(kTooFewPoints));
    EXPECT_FALSE(empty.neighbor_deg);
    const CellResult& four = a.cell(0, 0);  // 4 points in a line: too few, and no plane
    EXPECT_EQ(four.points, 4);
    EXPECT_EQ(four.reasons, static_cast<std::uint32_t>(kTooFewPoints | kNoPlane));
    EXPECT_EQ(a.count(Verdict::Unknown), 3);
    EXPECT_EQ(a.count(Verdict::Safe), 12 * 16 - 3);
    // The landing decision is the elevation map's: the empty cell's ground is unknown and keeps
    // every site away; the sparse cell's points, every 8 pixels on flat ground, may leave no gap
    // wider than one map cell, and then its ground is known.
    for (const LandingSite& s : a.sites) EXPECT_GT(std::max(std::abs(s.row - 8), std::abs(s.col - 10)), 1);
}

TEST(GridAnalysis, ALineOfPointsHasNoPlane) {
    Scene scene = groundScene(1e-4);
    thin(scene, {200, 240, 200, 240}, [](const Point& p) { return p.i == 210; });  // cell (5, 5)
    const GridAnalysis a = analyzeScene(scene, coarse());
    const CellResult& line = a.cell(5, 5);
    EXPECT_EQ(line.points, 40);
    EXPECT_FALSE(line.has_plane);
    EXPECT_EQ(line.verdict, Verdict::Unknown);
    EXPECT_EQ(line.reasons, static_cast<std::uint32_t>(kNoPlane));
    // Its neighbours lose one comparison but keep the others.
    ASSERT_TRUE(a.cell(5, 6).neighbor_deg);
    EXPECT_EQ(a.cell(5, 6).verdict, Verdict::Safe);
}

TEST(GridAnalysis, AnIsolatedPlaneHasNoNeighbours) {
    std::mt19937 rng(4);
    Scene scene = test::emptyScene(kCam);
    test::addPlane(scene, kCam, Vector3d(0, 0, 1), 3.0, {200, 240, 200, 240}, 1e-4, rng);
    const GridAnalysis a = analyzeScene(scene, coarse());
    const CellResult& lone = a.cell(5, 5);
    EXPECT_TRUE(lone.has_plane);
    EXPECT_FALSE(lone.neighbor_deg);
    EXPECT_EQ(lone.verdict, Verdict::Unknown);
    EXPECT_EQ(lone.reasons, static_cast<std::uint32_t>(kNoNeighbors));
    EXPECT_EQ(a.count(Verdict::Unknown), 12 * 16);
    EXPECT_TRUE(a.sites.empty());
}

TEST(GridAnalysis, ThinDataMustShowThatACellIsFlat) {
    // 20 degrees of slope, 160 points a cell with 3.6 cm of depth noise: slope sigma near 2.4 deg.
    std::mt19937 rng(5);
    Scene scene = test::emptyScene(kCam);
    const Vector3d n = test::tiltedNormal(Vector3d(0, 0, 1), 20.0, 0.0);
    test::addPlane(scene, kCam, n, 3.0 * n.z(), kWholeImage, 4e-3, rng, 0.1);
    AnalysisOptions o = coarse();
    o.max_residual_m = 1.0;
    o.slope_confidence = 3.0;
    const GridAnalysis strict = analyzeScene(scene, o);
    o.slope_confidence = 0.0;
    const GridAnalysis thesis = analyzeScene(scene, o);
    int uncertain = 0;
    for (std::size_t k = 0; k < strict.cells.size(); ++k) {
        const CellResult& c = strict.cells[k];
        ASSERT_TRUE(c.has_plane);
        const bool steep = c.slope_deg > 25.0;
        const bool unsure = !steep && c.slope_deg + 3.0 * c.slope_sigma_deg > 25.0;
        EXPECT_EQ(bool(c.reasons & kTooSteep), steep);
        EXPECT_EQ(bool(c.reasons & kSlopeUncertain), unsure);
        uncertain += unsure;
        if (unsure) {
            EXPECT_EQ(thesis.cells[k].verdict, Verdict::Safe) << "only the confidence test failed it";
        }
        if (!steep) {
            EXPECT_FALSE(thesis.cells[k].reasons & (kTooSteep | kSlopeUncertain));
        }
    }
    EXPECT_GT(uncertain, 20);
}

TEST(GridAnalysis, NeighbourAngleAtAFold) {
    // Two planes tilted +-10 degrees about the image's vertical meet along the column x = 0 (pixel
    // 320, the edge between columns 7 and 8): 20 degrees between them.
    Scene scene = test::emptyScene(kCam);
    std::mt19937 rng(6);
    const Vector3d left(std::sin(radians(10)), 0, std::cos(radians(10)));
    const Vector3d right(-left.x(), left.y(), left.z());
    ASSERT_NEAR(angleBetweenDegrees(left, right), 20.0, 1e-9);
    test::addPlane(scene, kCam, left, 3.0 * left.z(), {0, 320, 0, 480}, 0.0, rng);
    test::addPlane(scene, kCam, right, 3.0 * right.z(), {320, 640, 0, 480}, 0.0, rng);
    AnalysisOptions o = coarse();
    o.max_neighbor_deg = 7.0;
    const GridAnalysis a = analyzeScene(scene, o);
    // Away from the top and bottom rows a cell next to the fold has 3 of 8 neighbours across it.
    EXPECT_NEAR(*a.cell(5, 7).neighbor_deg, 3.0 * 20.0 / 8.0, 0.01);
    EXPECT_NEAR(*a.cell(5, 8).neighbor_deg, 3.0 * 20.0 / 8.0, 0.01);
    EXPECT_NEAR(*a.cell(0, 7).neighbor_deg, 2.0 * 20.0 / 5.0, 0.01);  // 5 neighbours on the top row
    EXPECT_NEAR(*a.cell(5, 3).neighbor_deg, 0.0, 0.01);
    EXPECT_EQ(a.cell(5, 7).reasons, static_cast<std::uint32_t>(kNeighborsDiffer));
    EXPECT_EQ(a.cell(5, 6).verdict, Verdict::Safe);
    EXPECT_NEAR(a.cell(5, 6).slope_deg, 10.0, 0.01);
}

TEST(GridAnalysis, OneAndTwoThreadsGiveTheSameResult) {
    Scene scene = test::emptyScene(kCam);
    std::mt19937 rng(7);
    for (int i = 0; i < 480; ++i)
        for (int j = 0; j < 640; ++j) {
            const bool on_box = j >= 100 && j < 230 && i >= 300 && i < 420;
            test::addPlane(scene, kCam, test::tiltedNormal(Vector3d(0, 0, 1), 4.0, 30.0), on_box ? 2.5 : 3.0,
                           {j, j + 1, i, i + 1}, 3e-4, rng, 0.7);
        }
    AnalysisOptions o;  // 30 x 30
    o.threads = 1;
    const GridAnalysis one = analyzeScene(scene, o);
    o.threads = 2;
    const GridAnalysis two = analyzeScene(scene, o);
    ASSERT_EQ(one.cells.size(), two.cells.size());
    EXPECT_GT(one.count(Verdict::Safe), 0);
    EXPECT_GT(one.count(Verdict::Unsafe), 0);
    for (std::size_t k = 0; k < one.cells.size(); ++k) {
        const CellResult &x = one.cells[k], &y = two.cells[k];
        ASSERT_EQ(x.points, y.points);
        EXPECT_EQ(x.verdict, y.verdict);
        EXPECT_EQ(x.reasons, y.reasons);
        EXPECT_EQ(x.normal, y.normal);
        EXPECT_EQ(x.centroid, y.centroid);
        EXPECT_EQ(x.slope_deg, y.slope_deg);
        EXPECT_EQ(x.slope_sigma_deg, y.slope_sigma_deg);
        EXPECT_EQ(x.neighbor_deg, y.neighbor_deg);
        EXPECT_EQ(x.kurtosis, y.kurtosis);
        EXPECT_EQ(x.rms_m, y.rms_m);
        EXPECT_EQ(x.max_residual_m, y.max_residual_m);
        EXPECT_EQ(x.size_m, y.size_m);
        for (int m = 0; m < 4; ++m) EXPECT_EQ(x.corners[m], y.corners[m]);
    }
    ASSERT_EQ(one.sites.size(), two.sites.size());
    for (std::size_t k = 0; k < one.sites.size(); ++k) {
        EXPECT_EQ(one.sites[k].row, two.sites[k].row);
        EXPECT_EQ(one.sites[k].col, two.sites[k].col);
        EXPECT_EQ(one.sites[k].score, two.sites[k].score);
    }
}

TEST(GridAnalysis, ReusingAResultGivesWhatAFreshOneGives) {
    Scene steep = test::emptyScene(kCam);
    std::mt19937 rng(9);
    const Vector3d n = test::tiltedNormal(Vector3d(0, 0, 1), 30.0, 45.0);
    test::addPlane(steep, kCam, n, 3.0 * n.z(), kWholeImage, 3e-4, rng, 0.5);
    const Scene level = groundScene(3e-4, 10);
    GridAnalysis reused;
    AnalysisOptions o;
    o.rows = 20;
    o.cols = 25;
    analyzeScene(steep, o, reused);
    o = coarse();
    analyzeScene(level, o, reused);
    const GridAnalysis fresh = analyzeScene(level, o);
    ASSERT_EQ(reused.cells.size(), fresh.cells.size());
    EXPECT_EQ(reused.rows(), 12);
    for (std::size_t k = 0; k < fresh.cells.size(); ++k) {
        EXPECT_EQ(reused.cells[k].verdict, fresh.cells[k].verdict);
        EXPECT_EQ(reused.cells[k].normal, fresh.cells[k].normal);
        EXPECT_EQ(reused.cells[k].neighbor_deg, fresh.cells[k].neighbor_deg);
    }
    ASSERT_EQ(reused.sites.size(), fresh.sites.size());
    for (std::size_t k = 0; k < fresh.sites.size(); ++k) EXPECT_EQ(reused.sites[k].score, fresh.sites[k].score);
}

TEST(GridAnalysis, CellsMatchFittingTheirPointsDirectly) {
    const Scene scene = groundScene(3e-4, 8);
    AnalysisOptions o = coarse();
    o.fit = FitMethod::Tls;
    const GridAnalysis a = analyzeScene(scene, o);
    const auto fit = fitPlane(scene.points, a.binning.cell(7, 2), FitMethod::Tls, o.up);
    ASSERT_TRUE(fit);
    EXPECT_LT(angleBetweenDegrees(fit->normal, a.cell(7, 2).normal), 1e-9);
    EXPECT_NEAR(slopeSigmaDegrees(*fit, o.up), a.cell(7, 2).slope_sigma_deg, 1e-9);
}

TEST(GridAnalysis, PointsOutsideTheImageAreIgnored) {
    Scene scene = groundScene(0.0);
    Point stray = scene.points.front();
    stray.j = 700;
    scene.points.push_back(stray);
    stray.j = 3;
    stray.i = -1;
    scene.points.push_back(stray);
    const GridAnalysis a = analyzeScene(scene, coarse());
    int total = 0;
    for (const CellResult& c : a.cells) total += c.points;
    EXPECT_EQ(total, 640 * 480);
}

TEST(GridAnalysis, NothingToSeeIsUnknownNotAnError) {
    const GridAnalysis none = analyzeScene(Scene{}, AnalysisOptions{});
    EXPECT_EQ(none.count(Verdict::Unknown), 30 * 30);
    EXPECT_TRUE(none.sites.empty());
    const GridAnalysis black = analyzeScene(test::emptyScene(kCam), coarse());
    EXPECT_EQ(black.count(Verdict::Unknown), 12 * 16);
}

TEST(GridAnalysis, ANanPointSpoilsItsCellOnly) {
    Scene scene = groundScene(1e-4);
    for (Point& p : scene.points)
        if (p.i == 130 && p.j == 170) p.x = std::numeric_limits<float>::quiet_NaN();  // cell (3, 4)
    for (FitMethod method : {FitMethod::Tls, FitMethod::Ols, FitMethod::Disparity}) {
        AnalysisOptions o = coarse();
        o.fit = method;
        const GridAnalysis a = analyzeScene(scene, o);
        EXPECT_EQ(a.cell(3, 4).verdict, Verdict::Unknown) << toString(method);
        EXPECT_EQ(a.cell(3, 4).reasons, static_cast<std::uint32_t>(kNoPlane)) << toString(method);
        EXPECT_EQ(a.count(Verdict::Safe), 12 * 16 - 1) << toString(method);
    }
    // Nor does it spoil the ground and the sites: the spoilt cell's centroid, summed with the
    // others to orient the vertical, once turned it away from the camera, and no site was left.
    const GridAnalysis clean = analyzeScene(groundScene(1e-4), coarse());
    const GridAnalysis spoilt = analyzeScene(scene, coarse());
    ASSERT_TRUE(clean.ground.valid);
    ASSERT_TRUE(spoilt.ground.valid);
    EXPECT_NEAR(spoilt.ground.camera_height_m, clean.ground.camera_height_m, 1e-3);
    ASSERT_FALSE(clean.sites.empty());
    ASSERT_EQ(spoilt.sites.size(), clean.sites.size());
    for (std::size_t k = 0; k < clean.sites.size(); ++k)
        EXPECT_LT((spoilt.sites[k].ground - clean.sites[k].ground).norm(), 1e-6) << k;
    // The cells' ground raster spans what the clean scene's does.
    EXPECT_EQ(spoilt.map.width, clean.map.width);
    EXPECT_EQ(spoilt.map.height, clean.map.height);
    EXPECT_LT((spoilt.map.origin - clean.map.origin).norm(), 1e-6);
}

TEST(GridAnalysis, OptionsAreChecked) {
    const Scene scene = groundScene(0.0);
    AnalysisOptions o;
    o.rows = 0;
    EXPECT_THROW(analyzeScene(scene, o), OptionsError);
    o = AnalysisOptions{};
    o.up = Vector3d(0, 0, 5);  // normalised, not rejected
    const GridAnalysis a = analyzeScene(scene, o);
    EXPECT_NEAR(a.options.up.norm(), 1.0, 1e-15);
}

// markMapHazards: a safe cell with a point in an obstructed or uneven map cell, or in one of its 8
// neighbours, is unsafe (map_hazard); cells further away keep their verdict.
TEST(GridAnalysis, MapHazardsMarkTheCellsOverAHazardAndBesideIt) {
    // 40 x 40 pixels, one point each on level ground 2 m down: x = (j - 20) cm, y = (i - 20) cm.
    Scene scene;
    scene.image = Image(40, 40);
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            Point p;
            p.i = i;
            p.j = j;
            p.x = 0.01f * static_cast<float>(j - 20);
            p.y = 0.01f * static_cast<float>(i - 20);
            p.z = 2.0f;
            scene.points.push_back(p);
        }
    const GridBinning binning(scene, 4, 4);  // cells of 10 x 10 pixels, 0.1 m
    GroundFrame frame;
    frame.valid = true;
    frame.up = {0, 0, -1};
    frame.offset = -2.0;
    frame.origin = {0, 0, 2.0};
    frame.axis_u = {1, 0, 0};
    frame.axis_v = {0, 1, 0};
    frame.camera_height_m = 2.0;
    // A map of 8 x 8 cells of 5 cm, centres at -0.2 + 0.05 k; one obstruction at cell (3, 3),
    // ground u, v in [-0.075, -0.025).
    ElevationMap map;
    map.resolution_m = 0.05;
    map.origin = {-0.2, -0.2};
    map.width = map.height = 8;
    FootprintMap footprints;
    footprints.width = footprints.height = 8;
    footprints.reasons.assign(64, 0);
    footprints.rise_m.assign(64, 0.0f);
    footprints.deviation_sigma_m.assign(64, 0.0f);
    footprints.reasons[map.index(3, 3)] = kMapObstruction;
    std::vector<CellResult> cells(16);
    for (CellResult& c : cells) c.verdict = Verdict::Safe;
    markMapHazards(scene, binning, frame, map, footprints, 0.10, cells);
    // The hazard's cell and its ring span u, v in [-0.125, 0.025): grid rows and columns 0 to 2.
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const CellResult& cell = cells[static_cast<std::size_t>(r) * 4 + c];
            const bool near = r <= 2 && c <= 2;
            EXPECT_EQ(cell.verdict, near ? Verdict::Unsafe : Verdict::Safe) << r << "," << c;
            EXPECT_EQ((cell.reasons & kMapHazard) != 0, near) << r << "," << c;
        }
    // An uneven map cell counts too; other reasons (unknown ground) do not.
    std::fill(footprints.reasons.begin(), footprints.reasons.end(), 0);
    footprints.reasons[map.index(7, 7)] = kMapUneven;
    footprints.reasons[map.index(0, 0)] = kMapUnknown;
    for (CellResult& c : cells) c = CellResult{}, c.verdict = Verdict::Safe;
    markMapHazards(scene, binning, frame, map, footprints, 0.10, cells);
    EXPECT_EQ(cells[15].verdict, Verdict::Unsafe);  // u, v 0.1 to 0.19 holds map cells 6 and 7
    EXPECT_EQ(cells[0].verdict, Verdict::Safe);
    // A rise the map does not call an obstruction (noise could make it) still makes the cells over
    // it unsafe where it reaches the limit within kMarginSigmas of its sigma; one further under
    // the limit does not.
    std::fill(footprints.reasons.begin(), footprints.reasons.end(), 0);
    footprints.rise_m[map.index(7, 7)] = 0.085f;
    footprints.deviation_sigma_m[map.index(7, 7)] = 0.02f;
    footprints.rise_m[map.index(0, 0)] = 0.09f;
    footprints.deviation_sigma_m[map.index(0, 0)] = 0.005f;
    for (CellResult& c : cells) c = CellResult{}, c.verdict = Verdict::Safe;
    markMapHazards(scene, binning, frame, map, footprints, 0.10, cells);
    EXPECT_EQ(cells[15].verdict, Verdict::Unsafe);
    EXPECT_EQ(cells[0].verdict, Verdict::Safe);
}

}  // namespace
}  // namespace landsite
