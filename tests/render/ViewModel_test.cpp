#include "landsite/render/ViewModel.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

// A 2 x 3 analysis written by hand: what each cell says is chosen to exercise every colour rule.
GridAnalysis handMadeAnalysis() {
    GridAnalysis a;
    a.options.rows = 2;
    a.options.cols = 3;
    a.options.max_slope_deg = 20.0;
    a.options.max_neighbor_deg = 30.0;
    a.cells.resize(6);
    for (int k = 0; k < 6; ++k) {
        CellResult& c = a.cells[k];
        c.row = k / 3;
        c.col = k % 3;
        c.pixels = {c.col * 10, c.col * 10 + 10, c.row * 8, c.row * 8 + 8};
        c.has_plane = true;
        c.verdict = Verdict::Safe;
        c.neighbor_deg = 5.0;
        c.kurtosis = 0.0;
    }
    a.cells[0].slope_deg = 0.0;
    a.cells[1].slope_deg = 20.0;  // at the limit: mid-scale
    a.cells[2].slope_deg = 75.0;  // beyond 2 x limit: clamps to the top
    a.cells[2].verdict = Verdict::Unsafe;
    a.cells[3].has_plane = false;  // too few points
    a.cells[3].verdict = Verdict::Unknown;
    a.cells[3].neighbor_deg.reset();
    a.cells[3].kurtosis.reset();
    a.cells[4].neighbor_deg.reset();  // a plane but no neighbours to compare with
    a.cells[4].kurtosis = 2.0;
    a.cells[5].neighbor_deg = 45.0;
    return a;
}

LandingSite site(int rank, int row, int col) {
    LandingSite s;
    s.rank = rank;
    s.row = row;
    s.col = col;
    return s;
}

TEST(ViewModel, ThresholdModeColoursByVerdict) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Threshold;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.cells.size(), 6u);
    EXPECT_EQ(m.cells[0].fill, kSafeColor);
    EXPECT_EQ(m.cells[2].fill, kUnsafeColor);
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);
    EXPECT_EQ(m.bar.title, "VERDICT");
    EXPECT_FALSE(m.bar.scale.has_value());
    ASSERT_EQ(m.bar.swatches.size(), 3u);
    EXPECT_EQ(m.bar.swatches[1].label, "UNSAFE");
    EXPECT_EQ(m.bar.swatches[1].color, kUnsafeColor);
}

TEST(ViewModel, SlopeModeMapsZeroToTwiceTheLimitOntoViridis) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Slope;
    const ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[0].fill, viridis(0.0));
    EXPECT_EQ(m.cells[1].fill, viridis(0.5));
    EXPECT_EQ(m.cells[2].fill, viridis(1.0));
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);  // no plane, no slope
    ASSERT_TRUE(m.bar.scale.has_value());
    EXPECT_EQ(m.bar.title, "SLOPE (DEG)");
    EXPECT_DOUBLE_EQ(m.bar.scale->min, 0.0);
    EXPECT_DOUBLE_EQ(m.bar.scale->max, 40.0);
    ASSERT_TRUE(m.bar.scale->threshold.has_value());
    EXPECT_DOUBLE_EQ(*m.bar.scale->threshold, 20.0);
}

TEST(ViewModel, NeighborAndKurtosisModesGreyWhereTheFigureIsMissing) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.color = ColorMode::Neighbor;
    ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[4].fill, kUnknownColor);
    EXPECT_EQ(m.cells[0].fill, viridis(5.0 / 60.0));
    EXPECT_EQ(m.cells[5].fill, viridis(45.0 / 60.0));
    EXPECT_DOUBLE_EQ(*m.bar.scale->threshold, 30.0);

    view.color = ColorMode::Kurtosis;
    m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[3].fill, kUnknownColor);
    EXPECT_EQ(m.cells[0].fill, viridis(0.25));  // 0 on -2 .. 6
    EXPECT_EQ(m.cells[4].fill, viridis(0.5));   // 2
    EXPECT_FALSE(m.bar.scale->threshold.has_value());
    EXPECT_EQ(m.bar.title, "KURTOSIS");
}

TEST(ViewModel, TopPicksHighlightsTheBestThreeByRankAndDimsTheRest) {
    GridAnalysis a = handMadeAnalysis();
    // Listed out of order, and four of them: only ranks 1..3 are picks.
    a.sites = {site(4, 1, 1), site(2, 0, 2), site(1, 1, 2), site(3, 0, 0)};
    ViewState view;
    view.color = ColorMode::TopPicks;
    const ViewModel m = buildViewModel(a, view);
    EXPECT_EQ(m.cells[5].pick_rank, 1);
    EXPECT_EQ(m.cells[2].pick_rank, 2);
    EXPECT_EQ(m.cells[0].pick_rank, 3);
    EXPECT_EQ(m.cells[4].pick_rank, 0);
    EXPECT_EQ(m.cells[5].fill, kPickColors[0]);
    EXPECT_EQ(m.cells[2].fill, kPickColors[1]);
    EXPECT_EQ(m.cells[0].fill, kPickColors[2]);
    EXPECT_EQ(m.cells[4].fill, kDimmedColor);
    EXPECT_EQ(m.cells[1].fill, kDimmedColor);
    EXPECT_EQ(m.bar.swatches.size(), 4u);
}

TEST(ViewModel, TopPickRanksIgnoreSitesOutsideTheGrid) {
    GridAnalysis a = handMadeAnalysis();
    a.sites = {site(1, 7, 7), site(2, 1, 0)};
    const std::vector<int> ranks = topPickRanks(a);
    EXPECT_EQ(ranks[3], 1);  // the first site that is a cell
    EXPECT_EQ(std::count(ranks.begin(), ranks.end(), 0), 5);
}

// A camera `height` m above level ground, looking straight down (its optical axis along the
// ground's down), f = 500 px, principal point (320, 240), a 4 x 4 grid of 1 m cells.
GridAnalysis levelGround(double height) {
    GridAnalysis a;
    a.options.rows = 4;
    a.options.cols = 4;
    a.options.vehicle_radius_m = 0.5;
    a.cells.resize(16);
    a.ground.valid = true;
    a.ground.up = {0, 0, -1};
    a.ground.offset = -height;
    a.ground.origin = {0, 0, height};
    a.ground.axis_u = {1, 0, 0};
    a.ground.axis_v = {0, 1, 0};
    a.ground.camera_height_m = height;
    a.camera.valid = true;
    a.camera.fx = a.camera.fy = 500.0;
    a.camera.cx = 320.0;
    a.camera.cy = 240.0;
    return a;
}

LandingSite siteAt(const GridAnalysis& a, int rank, Eigen::Vector2d ground) {
    LandingSite s;
    s.rank = rank;
    s.row = rank;  // distinct cells
    s.col = 0;
    s.ground = ground;
    s.centroid = a.ground.fromGround(ground);
    return s;
}

TEST(ViewModel, ARingBelowALevelCameraIsACircleOfFRoverHPixels) {
    GridAnalysis a = levelGround(4.0);
    a.sites = {siteAt(a, 1, {0, 0})};
    const std::vector<PickRing> rings = pickRings(a);
    ASSERT_EQ(rings.size(), 1u);
    const PickRing& ring = rings[0];
    EXPECT_EQ(ring.rank, 1);
    EXPECT_EQ(ring.color, kPickColors[0]);
    EXPECT_DOUBLE_EQ(ring.radius_m, 0.5);
    ASSERT_EQ(ring.pixels.size(), 48u);
    ASSERT_EQ(ring.points.size(), 48u);
    for (const Eigen::Vector2d& p : ring.pixels)  // 500 px x 0.5 m / 4 m about the image centre
        EXPECT_NEAR((p - Eigen::Vector2d(320, 240)).norm(), 62.5, 1e-9);
    // Point 0 lies along the ground's u axis, the camera's x: to the right of the centre.
    EXPECT_NEAR(ring.pixels[0].x(), 382.5, 1e-9);
    EXPECT_NEAR(ring.pixels[0].y(), 240.0, 1e-9);
    // Level, smooth, no planes: lifted the bare centimetre toward the camera (z = 4 - 0.01).
    EXPECT_NEAR(ring.lift_m, 0.01, 1e-12);
    for (const Eigen::Vector3d& p : ring.points) {
        EXPECT_NEAR(p.z(), 3.99, 1e-12);
        EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.5, 1e-12);
    }
}

TEST(ViewModel, ARingOnGroundSeenObliquelyIsAnEllipseNarrowerAcrossTheViewingDirection) {
    // The camera tilted 60 degrees about its x axis: the optical axis meets the ground 8 m away.
    const double tilt = radians(60.0), height = 4.0;
    GridAnalysis a = levelGround(height);
    a.ground.up = {0, std::sin(tilt), -std::cos(tilt)};  // unit, from the ground at the camera
    a.ground.offset = -height;
    a.ground.origin = -height * a.ground.up;  // the point below the camera
    a.ground.axis_u = {1, 0, 0};
    a.ground.axis_v = a.ground.axis_u.cross(a.ground.up);
    const Eigen::Vector3d on_axis(0, 0, height / std::cos(tilt));
    a.sites = {siteAt(a, 1, a.ground.toGround(on_axis))};
    const std::vector<PickRing> rings = pickRings(a);
    ASSERT_EQ(rings.size(), 1u);
    const std::vector<Eigen::Vector2d>& px = rings[0].pixels;
    ASSERT_EQ(px.size(), 48u);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Eigen::Vector2d& p : px) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    }
    // Across the view the disc's ends are 8 m away, as the centre: f R / 8 = 31.25 px either side.
    EXPECT_NEAR(px[0].x() - 320.0, 31.25, 1e-9);
    EXPECT_NEAR(x1 - x0, 62.5, 0.2);  // the widest points sit a little nearer the camera
    // Along it the disc is foreshortened by cos 60 and its near half is larger: 16.52 px toward
    // the camera's foot (at 7.567 m), 14.82 px away (8.433 m).
    EXPECT_NEAR(240.0 - y0, 16.52, 0.01);
    EXPECT_NEAR(y1 - 240.0, 14.82, 0.01);
    // The ring is lifted along the ground's up, not the optical axis.
    const Eigen::Vector3d lifted = rings[0].points[0] - a.ground.fromGround(a.sites[0].ground + Eigen::Vector2d(0.5, 0));
    EXPECT_NEAR((lifted - rings[0].lift_m * a.ground.up).norm(), 0.0, 1e-12);
}

TEST(ViewModel, RingLiftClearsTheRoughnessThePlanesAndTheSlope) {
    std::vector<CellResult> cells(3);
    cells[0].has_plane = true;
    cells[0].rms_m = 0.01;  // its plane is drawn 3 cm toward the eye
    cells[1].has_plane = true;
    cells[1].rms_m = 0.002;
    cells[2].rms_m = 0.5;   // no plane: not drawn, ignored
    LandingSite site;
    site.roughness_m = 0.02;
    const std::vector<int> under = {0, 1, 2};
    EXPECT_NEAR(ringLiftM(site, 0.5, cells, under), 0.01 + 0.03, 1e-12);
    site.roughness_m = 0.05;
    EXPECT_NEAR(ringLiftM(site, 0.5, cells, under), 0.01 + 0.05, 1e-12);
    site.slope_deg = 45.0;  // a rise of one radius across it
    EXPECT_NEAR(ringLiftM(site, 0.5, cells, under), 0.01 + 0.05 + 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(planeLiftM(cells[0]), 0.03);
    cells[0].rms_m = 1.0;
    EXPECT_DOUBLE_EQ(planeLiftM(cells[0]), 0.1);  // capped
}

TEST(ViewModel, TopPicksModeCarriesTheBestThreeRingsInMedalColours) {
    GridAnalysis a = levelGround(4.0);
    a.sites = {siteAt(a, 4, {1.5, 0}), siteAt(a, 2, {-1.5, 0}), siteAt(a, 1, {0, 0}), siteAt(a, 3, {0, 1.5})};
    a.sites[0].row = 0;  // ranks 4 and 1 would share row 1's cell 0
    ViewState view;
    view.color = ColorMode::TopPicks;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.rings.size(), 3u);
    EXPECT_EQ(m.rings[0].site, 2);
    EXPECT_EQ(m.rings[1].site, 1);
    EXPECT_EQ(m.rings[2].site, 3);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(m.rings[k].rank, k + 1);
        EXPECT_EQ(m.rings[k].color, kPickColors[k]);
    }
    // The second ring 1.5 m to the left: 187.5 px left of the centre.
    double mean_x = 0;
    for (const Eigen::Vector2d& p : m.rings[1].pixels) mean_x += p.x() / m.rings[1].pixels.size();
    EXPECT_NEAR(mean_x, 320.0 - 187.5, 1e-6);
    // Other modes draw no rings, nor does a scene without a ground frame.
    view.color = ColorMode::Threshold;
    EXPECT_TRUE(buildViewModel(a, view).rings.empty());
    view.color = ColorMode::TopPicks;
    a.ground.valid = false;
    EXPECT_TRUE(buildViewModel(a, view).rings.empty());
}

TEST(ViewModel, WithoutACameraModelTheRingIsOnlyIn3D) {
    GridAnalysis a = levelGround(4.0);
    a.camera.valid = false;
    a.sites = {siteAt(a, 1, {0, 0})};
    const std::vector<PickRing> rings = pickRings(a);
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(rings[0].pixels.empty());
    EXPECT_EQ(rings[0].points.size(), 48u);
}

TEST(ViewModel, ARingReachingBehindTheCameraHasNoPixels) {
    GridAnalysis a = levelGround(0.3);  // a 0.5 m disc reaches behind a lens 0.3 m up, tilted
    a.ground.up = Eigen::Vector3d(0, 1, -1).normalized();
    a.ground.offset = -0.3;
    a.ground.origin = -0.3 * a.ground.up;
    a.ground.axis_v = a.ground.axis_u.cross(a.ground.up);
    a.sites = {siteAt(a, 1, {0, 0})};  // below the lens: half the disc is behind the image plane
    const std::vector<PickRing> rings = pickRings(a);
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_TRUE(rings[0].pixels.empty());
}

// No site, and a miss at the centre that an obstruction 0.6 m out, within the margin, stops; an
// unseen map cell under its disc too.
GridAnalysis noSiteBelowTheCamera(double height) {
    GridAnalysis a = levelGround(height);
    a.elevation.resolution_m = 0.05;
    NearestMiss miss;
    miss.failed = SiteTest::Margin;
    miss.ground = {0, 0};
    miss.centre = a.ground.fromGround(miss.ground);
    miss.blocking = {{0, 0, {0.6, 0.0}, 0.2, kMapObstruction}, {0, 0, {0.2, 0.0}, 0.0, kMapUnknown | kMapNoPlane}};
    a.nearest_miss = miss;
    return a;
}

TEST(ViewModel, WithNoSiteTopPicksDrawsTheNearestMissAndWhatStopsIt) {
    const GridAnalysis a = noSiteBelowTheCamera(4.0);
    ViewState view;
    view.color = ColorMode::TopPicks;
    const ViewModel m = buildViewModel(a, view);
    // The vehicle's disc and, the margin being what stops it, radius + margin: white, unranked.
    ASSERT_EQ(m.rings.size(), 2u);
    EXPECT_DOUBLE_EQ(m.rings[0].radius_m, 0.5);
    EXPECT_DOUBLE_EQ(m.rings[1].radius_m, 0.75);
    for (const PickRing& ring : m.rings) {
        EXPECT_EQ(ring.rank, 0) << "no rank label";
        EXPECT_EQ(ring.color, kMissColor);
        ASSERT_EQ(ring.pixels.size(), 48u);
        EXPECT_NEAR((ring.pixels[0] - Eigen::Vector2d(320, 240)).norm(), 500.0 * ring.radius_m / 4.0, 1e-9);
    }
    ASSERT_EQ(m.marks.size(), 2u);
    EXPECT_EQ(m.marks[0].color, kObstructionColor);
    EXPECT_EQ(m.marks[1].color, kUnseenColor);
    // The post's top, 0.2 m up, 3.8 m from the lens: its 5 cm square 6.58 px wide, 78.9 px right.
    ASSERT_TRUE(m.marks[0].has_pixels);
    Eigen::Vector2d middle = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : m.marks[0].pixels) middle += p / 4.0;
    EXPECT_NEAR(middle.x(), 320.0 + 500.0 * 0.6 / 3.8, 1e-9);
    EXPECT_NEAR(middle.y(), 240.0, 1e-9);
    EXPECT_NEAR(m.marks[0].pixels[1].x() - m.marks[0].pixels[0].x(), 500.0 * 0.05 / 3.8, 1e-9);
    // In 3D lifted a centimetre toward the camera.
    for (const Eigen::Vector3d& p : m.marks[0].corners) EXPECT_NEAR(p.z(), 4.0 - 0.2 - 0.01, 1e-12);
    // The legend names the circle and the two reasons shown, gravest first.
    EXPECT_EQ(m.bar.title, "NO SITE");
    ASSERT_EQ(m.bar.swatches.size(), 3u);
    EXPECT_EQ(m.bar.swatches[0].label, "NEAREST MISS");
    EXPECT_EQ(m.bar.swatches[1].label, "OBSTRUCTION");
    EXPECT_EQ(m.bar.swatches[1].color, kObstructionColor);
    EXPECT_EQ(m.bar.swatches[2].label, "UNSEEN");
}

TEST(ViewModel, TheMissIsDrawnOnlyInTopPicksAndOnlyWithoutASite) {
    GridAnalysis a = noSiteBelowTheCamera(4.0);
    ViewState view;
    view.color = ColorMode::Threshold;
    EXPECT_TRUE(buildViewModel(a, view).marks.empty());
    EXPECT_TRUE(buildViewModel(a, view).rings.empty());
    view.color = ColorMode::TopPicks;
    a.nearest_miss->failed = SiteTest::Confidence;  // no margin ring when the margin is not it
    EXPECT_EQ(buildViewModel(a, view).rings.size(), 1u);
    a.sites = {siteAt(a, 1, {1, 0})};
    const ViewModel with_site = buildViewModel(a, view);
    ASSERT_EQ(with_site.rings.size(), 1u);
    EXPECT_EQ(with_site.rings[0].rank, 1);
    EXPECT_TRUE(with_site.marks.empty());
    EXPECT_EQ(with_site.bar.title, "TOP PICKS");
}

TEST(ViewModel, ABlockingCellTakesTheColourOfItsGravestReason) {
    EXPECT_EQ(missReasonColor(kMapUnknown | kMapObstruction), kObstructionColor);
    EXPECT_EQ(missReasonColor(kMapUneven | kMapSteep), kSteepColor);
    EXPECT_EQ(missReasonColor(kMapUneven | kMapUnknown), kUnevenColor);
    EXPECT_EQ(missReasonColor(kMapOffGround), kOffGroundColor);
    EXPECT_EQ(missReasonColor(kMapNoPlane), kUnseenColor);
    EXPECT_STREQ(missReasonLabel(kMapUneven), "UNEVEN");
    EXPECT_STREQ(missReasonLabel(kMapUnknown), "UNSEEN");
}

// A 4 x 3 elevation map of 0.1 m cells under levelGround's camera: heights 0 to 11 cm in
// reading order, cell 5 unknown, cell 6 a filled gap, cell 11 outside the view; the footprints'
// plane everywhere but cell 0, p_safe 0.999 (three nines) but cell 1's 0.9.
GridAnalysis groundWithAMap(double height) {
    GridAnalysis a = levelGround(height);
    ElevationMap& m = a.elevation;
    m.resolution_m = 0.1;
    m.width = 4;
    m.height = 3;
    m.origin = {-0.15, -0.1};
    m.count.assign(12, 10);
    m.filled.assign(12, 0);
    m.in_view.assign(12, 1);
    m.mean_m.resize(12);
    for (int k = 0; k < 12; ++k) m.mean_m[k] = 0.01f * k;
    m.count[5] = 0;
    m.mean_m[5] = std::nanf("");
    m.count[6] = 0;
    m.filled[6] = 1;
    m.in_view[11] = 0;
    FootprintMap& f = a.footprints;
    f.width = 4;
    f.height = 3;
    f.has_plane.assign(12, 1);
    f.has_plane[0] = 0;
    f.plane_height_m.assign(12, 0.02f);
    f.p_safe.assign(12, 0.999f);
    f.p_safe[1] = 0.9f;
    return a;
}

TEST(ViewModel, TheHeightLayerIsASquareAMapCellOnItsHeightScaledOverTheKnownHeights) {
    GridAnalysis a = groundWithAMap(4.0);
    a.options.max_obstacle_m = 0.02;  // two limits: 4 cm, narrower than the heights' spread
    const std::optional<ColorScale> scale = mapLayerScale(a, ColorMode::Elevation);
    ASSERT_TRUE(scale);
    EXPECT_EQ(scale->unit, "CM");
    // Of the 11 known heights sorted (0..11 cm but 5), entry floor(0.02 x 10) = 0 and
    // floor(0.98 x 10) = 9: 0 and 10 cm; the 11 cm cell clamps to the top.
    EXPECT_DOUBLE_EQ(scale->min, 0.0);
    EXPECT_DOUBLE_EQ(scale->max, 10.0);
    ViewState view;
    view.color = ColorMode::Elevation;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.marks.size(), 11u) << "every cell with a height; the unknown one has none";
    EXPECT_EQ(m.marks[0].color, viridis(0.0));
    EXPECT_EQ(m.marks.back().color, viridis(1.0));
    // Cell 1 (centre u -0.05, v -0.1) at 1 cm: 3.99 m from the lens, lifted 1 cm in 3D.
    Eigen::Vector2d middle = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : m.marks[1].pixels) middle += p / 4.0;
    EXPECT_NEAR(middle.x(), 320.0 - 500.0 * 0.05 / 3.99, 1e-9);
    EXPECT_NEAR(middle.y(), 240.0 - 500.0 * 0.1 / 3.99, 1e-9);
    EXPECT_NEAR(m.marks[1].corners[0].z(), 4.0 - 0.01 - 0.01, 1e-6);
    EXPECT_EQ(m.bar.title, "HEIGHT (CM)");
    for (const CellView& c : m.cells) EXPECT_EQ(c.fill.a, 0.0f) << "the image is not tinted under the map";
    // A level map under noise: at least two obstacle limits of range.
    a.options.max_obstacle_m = 0.1;
    EXPECT_DOUBLE_EQ(mapLayerScale(a, ColorMode::Elevation)->max, 20.0);
}

TEST(ViewModel, ThePSafeLayerIsInNinesWithTheConfidenceAsItsLimit) {
    const GridAnalysis a = groundWithAMap(4.0);
    const std::optional<ColorScale> scale = mapLayerScale(a, ColorMode::PSafe);
    ASSERT_TRUE(scale);
    EXPECT_NEAR(*scale->threshold, 2.0, 1e-9);  // --confidence 0.99
    ViewState view;
    view.color = ColorMode::PSafe;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.marks.size(), 11u) << "cell 0 has no footprint plane";
    const auto nines = [](float p) { return -std::log10(1.0 - double(p)); };
    EXPECT_NEAR(nines(0.9f), 1.0, 1e-6);
    EXPECT_EQ(m.marks[0].color, viridis(nines(0.9f) / 4.0));    // cell 1: one nine of four
    EXPECT_EQ(m.marks[1].color, viridis(nines(0.999f) / 4.0));  // cell 2: three
}

TEST(ViewModel, TheUnseenLayerShowsTheGroundWithoutPointsAndTheFilledGaps) {
    const GridAnalysis a = groundWithAMap(4.0);
    ViewState view;
    view.color = ColorMode::Unseen;
    const ViewModel m = buildViewModel(a, view);
    ASSERT_EQ(m.marks.size(), 3u);
    EXPECT_EQ(m.marks[0].color, kUnseenColor);  // cell 5: no point
    EXPECT_EQ(m.marks[1].color, kFilledColor);  // cell 6: filled from both sides
    EXPECT_EQ(m.marks[2].color, kUnseenColor);  // cell 11: outside the view
    // Cell 5 stands on its footprint's plane, 2 cm up.
    EXPECT_NEAR(m.marks[0].corners[0].z(), 4.0 - 0.02 - 0.01, 1e-6);
    EXPECT_EQ(m.bar.swatches.size(), 2u);
    EXPECT_EQ(m.bar.swatches[1].label, "FILLED GAP");
    // In 3D the cells' planes make way for the map, but selected ones stay.
    view.mode = ViewMode::View3D;
    GridAnalysis planes = a;
    planes.cells[0].has_plane = planes.cells[1].has_plane = true;
    view.selection = {{0, 1}};
    const ViewModel in3d = buildViewModel(planes, view);
    ASSERT_EQ(in3d.plane_cells.size(), 1u);
    EXPECT_EQ(in3d.plane_cells[0], 1);
}

// A 4 x 4 ground map of 0.25 m pixels over u, v in [-0.5, 0.25], every pixel its own cell
// k = 4 y + x, all safe but cell 5.
GroundMap smallMap() {
    GroundMap map;
    map.resize(4, 4);
    map.resolution_m = 0.25;
    map.origin = {-0.5, -0.5};
    map.grid_cols = 4;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            map.state[map.index(x, y)] = GroundState::Safe;
            map.cell[map.index(x, y)] = 4 * y + x;
        }
    map.state[map.index(1, 1)] = GroundState::Unsafe;
    return map;
}

TEST(ViewModel, CellsUnderADiscAreTheSafeOnesWhosePixelsItHolds) {
    const GroundMap map = smallMap();
    // About (0, 0), pixel (2, 2): within 0.26 m lie (2, 2) and its four neighbours, (1, 2) and
    // (2, 1) among them; (1, 1) is a diagonal 0.354 m away.
    EXPECT_EQ(cellsUnderDisc(map, {0, 0}, 0.26), (std::vector<int>{6, 9, 10, 11, 14}));
    // 0.36 m takes the diagonals too, but cell 5 is unsafe.
    EXPECT_EQ(cellsUnderDisc(map, {0, 0}, 0.36), (std::vector<int>{6, 7, 9, 10, 11, 13, 14, 15}));
    EXPECT_TRUE(cellsUnderDisc(map, {5, 5}, 0.5).empty());  // off the map
    EXPECT_TRUE(cellsUnderDisc(GroundMap{}, {0, 0}, 0.5).empty());
}

TEST(ViewModel, TopPicksHighlightTheCellsUnderTheDiscsTheBetterPickWinning) {
    GridAnalysis a = levelGround(4.0);
    a.map = smallMap();
    a.options.vehicle_radius_m = 0.26;
    LandingSite best = siteAt(a, 1, {0, 0});
    best.row = 2;
    best.col = 2;
    LandingSite second = siteAt(a, 2, {0.25, 0.25});  // pixel (3, 3), its disc sharing cells 11, 14
    second.row = 3;
    second.col = 3;
    a.sites = {second, best};
    const std::vector<int> ranks = topPickRanks(a);
    for (int k : {6, 9, 10, 11, 14}) EXPECT_EQ(ranks[k], 1) << "cell " << k;
    EXPECT_EQ(ranks[15], 2);  // the second's only cell the first does not hold
    EXPECT_EQ(ranks[7], 0);   // a diagonal neither disc reaches
    EXPECT_EQ(ranks[0], 0);
    EXPECT_EQ(ranks[5], 0);  // unsafe ground is never highlighted
}

// The renderer keeps its view model across frames while these say it would come out the same.
TEST(ViewModel, OnlyWhatTheModelReadsOfTheViewAsksForANewOne) {
    const ViewState start;
    ViewState moved = start;
    moved.camera.yaw = 30;
    moved.image.zoom = 4;
    moved.point_size = 7;
    moved.tint_opacity = 0.2f;
    EXPECT_TRUE(sameViewModel(start, moved)) << "a drag, a zoom, the point size: the same cells and colours";
    const auto differs = [&](auto change) {
        ViewState other = start;
        change(other);
        return !sameViewModel(start, other);
    };
    EXPECT_TRUE(differs([](ViewState& v) { v.mode = ViewMode::View3D; }));
    EXPECT_TRUE(differs([](ViewState& v) { v.color = ColorMode::Elevation; }));
    EXPECT_TRUE(differs([](ViewState& v) { v.overlay3d = false; }));
    EXPECT_TRUE(differs([](ViewState& v) { v.show_planes = false; }));
    EXPECT_TRUE(differs([](ViewState& v) { v.selection = {{1, 2}}; }));
}

TEST(ViewModel, SelectionDrivesOverlayIn2DAndPlanesIn3D) {
    const GridAnalysis a = handMadeAnalysis();
    ViewState view;
    view.selection = {{0, 1}, {1, 0}, {5, 5}};  // the last is outside the grid
    ViewModel m = buildViewModel(a, view);
    EXPECT_TRUE(m.cells[1].selected);
    EXPECT_TRUE(m.cells[3].selected);
    EXPECT_FALSE(m.cells[0].selected);
    EXPECT_EQ(m.overlay_cells, (std::vector<int>{1, 3}));
    EXPECT_TRUE(m.plane_cells.empty());  // 2D draws no planes but the overlay's

    view.overlay3d = false;
    EXPECT_TRUE(buildViewModel(a, view).overlay_cells.empty());

    view.mode = ViewMode::View3D;
    m = buildViewModel(a, view);
    EXPECT_TRUE(m.overlay_cells.empty());
    EXPECT_EQ(m.plane_cells, (std::vector<int>{0, 1, 2, 4, 5}));  // cell 3 has no plane
    view.show_planes = false;  // key B
    EXPECT_TRUE(buildViewModel(a, view).plane_cells.empty());
}

TEST(ViewModel, CellsCarryTheirIdsAndPixelBounds) {
    const GridAnalysis a = handMadeAnalysis();
    const ViewModel m = buildViewModel(a, ViewState{});
    EXPECT_EQ(m.rows, 2);
    EXPECT_EQ(m.cols, 3);
    EXPECT_EQ(m.cells[5].id, (CellId{1, 2}));
    EXPECT_EQ(m.cells[5].pixels.x0, 20);
    EXPECT_EQ(m.cells[5].pixels.y1, 16);
    EXPECT_FALSE(m.cells[3].has_plane);
}

TEST(ViewModel, ToleratesAnAnalysisWithTooFewCells) {
    GridAnalysis a = handMadeAnalysis();
    a.cells.resize(4);  // a caller's mistake must not read past the vector
    const ViewModel m = buildViewModel(a, ViewState{});
    EXPECT_EQ(m.cells.size(), 4u);
}

TEST(ViewModel, ColorScalePositionClamps) {
    const ColorScale s{"X", "", -2.0, 6.0, std::nullopt};
    EXPECT_DOUBLE_EQ(s.position(-2.0), 0.0);
    EXPECT_DOUBLE_EQ(s.position(2.0), 0.5);
    EXPECT_DOUBLE_EQ(s.position(100.0), 1.0);
    EXPECT_DOUBLE_EQ(s.position(-100.0), 0.0);
}

}  // namespace
}  // namespace landsite
