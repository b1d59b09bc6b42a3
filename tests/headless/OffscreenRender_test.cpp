// The renderer's pictures, read back from an EGL offscreen framebuffer and checked pixel by pixel
// against what the view model, the colour map and an independent GLM projection say.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <utility>
#include <span>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "PixelTest.h"
#include "QuadGeometry.h"
#include "common/SkipOrFail.h"
#include "common/TempFolder.h"

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Units.h"
#include "landsite/headless/OffscreenContext.h"
#include "landsite/render/Camera.h"
#include "landsite/render/ColorBarImage.h"
#include "landsite/render/RankLabel.h"
#include "landsite/render/Renderer.h"
#include "landsite/render/ViewModel.h"

namespace landsite {
namespace {

using test::near;
using test::Picture;
using test::Rgb8;
using test::toRgb8;

// The scene of the pixel tests: a 160 x 120 pinhole view (f = 160 px) of ground 3 m away, flat in
// the left half of the image and rising at 40 degrees in the right half, one point per pixel,
// the fold on the boundary between grid columns 3 and 4 of a 6 x 8 grid (20 x 20 px cells).
constexpr int kW = 160, kH = 120, kRows = 6, kCols = 8;
constexpr double kF = 160.0, kCx = 80.0, kCy = 60.0, kHeight = 3.0, kSteepDeg = 40.0;

Scene foldScene(bool patterned_image) {
    Scene scene;
    scene.image = Image(kW, kH);
    const double t = std::tan(radians(kSteepDeg));
    for (int i = 0; i < kH; ++i)
        for (int j = 0; j < kW; ++j) {
            const double u = (j + 0.5 - kCx) / kF, v = (i + 0.5 - kCy) / kF;
            const double z = u < 0 ? kHeight : kHeight / (1.0 - t * u);  // z = h + t x beyond the fold
            Point p;
            p.x = static_cast<float>(u * z);
            p.y = static_cast<float>(v * z);
            p.z = static_cast<float>(z);
            p.i = i;
            p.j = j;
            const std::size_t k = scene.image.sampleIndex(i, j);
            if (patterned_image) {
                // Every pixel differs from its neighbours, so a shift of one shows.
                scene.image.rgb[k + 0] = static_cast<std::uint16_t>((j * 37 + i * 11) % 256);
                scene.image.rgb[k + 1] = static_cast<std::uint16_t>((i * 53 + j * 5) % 256);
                scene.image.rgb[k + 2] = static_cast<std::uint16_t>((i * j * 7 + 13) % 256);
            } else {
                scene.image.rgb[k + 0] = scene.image.rgb[k + 1] = scene.image.rgb[k + 2] = 128;
            }
            p.r = scene.image.rgb[k + 0];
            p.g = scene.image.rgb[k + 1];
            p.b = scene.image.rgb[k + 2];
            scene.points.push_back(p);
        }
    return scene;
}

AnalysisOptions foldOptions() {
    AnalysisOptions options;
    options.rows = kRows;
    options.cols = kCols;
    options.threads = 1;
    return options;
}

// One context and renderer per test; skips when the machine has no EGL at all. The renderer has
// the built-in shaders, as an installed landsite does: no test here needs shaders/ at run time.
class OffscreenRender : public test::PassTest {
protected:
    void SetUp() override {
        PassTest::SetUp();  // a kW x kH context
        if (IsSkipped() || HasFatalFailure()) return;
        renderer_ = std::make_unique<Renderer>();
    }

    Picture render(const ViewState& view, int width = kW, int height = kH, std::span<const WindowRect> covered = {}) {
        context_->resize(width, height);
        renderer_->draw(view, width, height, covered);
        return Picture(context_->readRgb(), width, height);
    }

    std::unique_ptr<Renderer> renderer_;
};

// Centre pixel of a grid cell of the fold scene, at image size.
int cellCentreX(int col) { return col * (kW / kCols) + kW / kCols / 2; }
int cellCentreY(int row) { return row * (kH / kRows) + kH / kRows / 2; }

TEST_F(OffscreenRender, ThresholdModeTintsCellsInTheLegendsSafeAndUnsafeColours) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    ASSERT_EQ(analysis.cell(2, 1).verdict, Verdict::Safe);
    ASSERT_EQ(analysis.cell(2, 6).verdict, Verdict::Unsafe);
    ASSERT_NEAR(analysis.cell(2, 6).slope_deg, kSteepDeg, 1.0);
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.color = ColorMode::Threshold;
    view.show_color_bar = false;
    const Picture pic = render(view);

    const Rgb8 safe = pic.at(cellCentreX(1), cellCentreY(2));
    const Rgb8 unsafe = pic.at(cellCentreX(6), cellCentreY(2));
    EXPECT_GT(safe.b, safe.r + 30);
    EXPECT_GT(unsafe.r, unsafe.b + 30);
    // Over the uniform grey image the photo's shading is 1: the legend's swatches themselves.
    EXPECT_TRUE(near(safe, toRgb8(kSafeColor), 2));
    EXPECT_TRUE(near(unsafe, toRgb8(kUnsafeColor), 2));
}

TEST_F(OffscreenRender, SetAnalysisRecoloursWithoutANewUploadOnTheSameGrid) {
    const Scene scene = foldScene(false);
    AnalysisOptions options = foldOptions();
    renderer_->setScene(scene, analyzeScene(scene, options));
    options.max_slope_deg = 45.0;  // now the 40 degree half is safe too
    const GridAnalysis lenient = analyzeScene(scene, options);
    ASSERT_EQ(lenient.cell(2, 6).verdict, Verdict::Safe);
    EXPECT_TRUE(renderer_->setAnalysis(lenient));
    ViewState view;
    view.show_color_bar = false;
    const Rgb8 c = render(view).at(cellCentreX(6), cellCentreY(2));
    EXPECT_TRUE(near(c, toRgb8(kSafeColor), 2));
    options.rows = 3;  // another grid: the points would need sorting again
    EXPECT_FALSE(renderer_->setAnalysis(analyzeScene(scene, options)));
}

// A selected cell in 2D keeps its verdict's colour inside a white frame kSelectionFramePx wide.
TEST_F(OffscreenRender, ASelectedCellIsFramedInWhiteAndKeepsItsVerdictIn2D) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.show_color_bar = false;
    view.overlay3d = false;  // the overlay's points would cover the cell
    const Picture plain = render(view);
    // Nothing selected, no white anywhere, also where cells' edges fall inside pixels (a scale of
    // 1.37): there the pixel's centre lies outside a quad that covers part of it.
    const Picture scaled = render(view, 219, 137);
    int whitish = 0;
    for (int y = 0; y < 137; ++y)
        for (int x = 0; x < 219; ++x) {
            const Rgb8 c = scaled.at(x, y);
            whitish += c.r > 150 && c.g > 150 && c.b > 150;
        }
    EXPECT_EQ(whitish, 0);
    view.selection = {{2, 1}, {4, 6}};
    const Picture pic = render(view);
    const Rgb8 white = toRgb8(kSelectedColor);
    for (const CellId& id : view.selection) {
        const int x0 = id.second * 20, y0 = id.first * 20, cx = cellCentreX(id.second), cy = cellCentreY(id.first);
        const std::string cell = std::to_string(id.first) + "," + std::to_string(id.second);
        EXPECT_TRUE(near(pic.at(cx, cy), plain.at(cx, cy), 2)) << "cell " << cell << ": its verdict, as unselected";
        EXPECT_FALSE(near(pic.at(cx, cy), white, 40)) << "cell " << cell;
        for (int d = 0; d < static_cast<int>(kSelectionFramePx); ++d) {
            EXPECT_TRUE(near(pic.at(x0 + d, cy), white, 2)) << "cell " << cell << ", left frame " << d;
            EXPECT_TRUE(near(pic.at(x0 + 19 - d, cy), white, 2)) << "cell " << cell << ", right frame " << d;
            EXPECT_TRUE(near(pic.at(cx, y0 + d), white, 2)) << "cell " << cell << ", top frame " << d;
        }
        // Inside the frame, the cell's darker outline keeps it apart from a light photo.
        EXPECT_FALSE(near(pic.at(x0 + static_cast<int>(kSelectionFramePx), cy), white, 40)) << "cell " << cell;
    }
    // A cell not selected keeps its verdict colour, and its edge is not white.
    const Rgb8 other = pic.at(cellCentreX(0), cellCentreY(2));
    EXPECT_TRUE(near(other, toRgb8(kSafeColor), 2));
    EXPECT_FALSE(near(pic.at(1, cellCentreY(2)), white, 40));

    // The overlay of the selected cells' points and planes (on by default) leaves the frames on top.
    view.overlay3d = true;
    const Picture overlaid = render(view);
    int changed = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) changed += !near(overlaid.at(x, y), pic.at(x, y), 3);
    EXPECT_GT(changed, 0) << "the overlay is drawn";
    for (const CellId& id : view.selection) {
        const int x0 = id.second * 20, y0 = id.first * 20;
        int white_frame = 0, frame_pixels = 0;
        for (int y = y0; y < y0 + 20; ++y)
            for (int x = x0; x < x0 + 20; ++x) {
                const int edge = std::min(std::min(x - x0, x0 + 19 - x), std::min(y - y0, y0 + 19 - y));
                if (edge >= static_cast<int>(kSelectionFramePx)) continue;
                ++frame_pixels;
                white_frame += near(overlaid.at(x, y), white, 2);
            }
        EXPECT_EQ(white_frame, frame_pixels) << "cell " << id.first << "," << id.second;
    }
}

TEST_F(OffscreenRender, TwoDAtImageSizeIsTheImagePixelForPixel) {
    const Scene scene = foldScene(true);
    renderer_->setScene(scene, analyzeScene(scene, foldOptions()));
    ViewState view;
    view.tint_opacity = 0.0f;
    view.show_color_bar = false;
    const Picture pic = render(view);
    const std::vector<std::uint8_t> want = scene.image.toRgb8();
    int worst = 0;
    for (std::size_t k = 0; k < want.size(); ++k)
        worst = std::max(worst, std::abs(static_cast<int>(pic.bytes()[k]) - want[k]));
    EXPECT_LE(worst, 1) << "the 2D view is not the image pixel for pixel";
    EXPECT_EQ(renderer_->imageRect(kW, kH).x, 0.0f);
    EXPECT_EQ(renderer_->imageRect(kW, kH).width, static_cast<float>(kW));
}

TEST_F(OffscreenRender, TwoDKeepsTheImageAspectInAWideViewport) {
    const Scene scene = foldScene(true);
    renderer_->setScene(scene, analyzeScene(scene, foldOptions()));
    ViewState view;
    view.tint_opacity = 0.0f;
    view.show_color_bar = false;
    const Picture pic = render(view, 2 * kW + 40, 2 * kH);  // scale 2, 20 px bars either side
    const Renderer::ImageRect rect = renderer_->imageRect(2 * kW + 40, 2 * kH);
    EXPECT_EQ(rect.x, 20.0f);
    EXPECT_EQ(rect.width, 2.0f * kW);
    const Rgb8 bg = {static_cast<int>(std::lround(kBackground[0] * 255)),
                     static_cast<int>(std::lround(kBackground[1] * 255)),
                     static_cast<int>(std::lround(kBackground[2] * 255))};
    EXPECT_TRUE(near(pic.at(5, kH), bg, 1));
    EXPECT_TRUE(near(pic.at(2 * kW + 35, kH), bg, 1));
}

TEST_F(OffscreenRender, ColorBarEndsHaveTheMapsEndColours) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.color = ColorMode::Slope;
    const int w = 2 * kW, h = 2 * kH;
    const Picture pic = render(view, w, h);
    // Where the bar is, from the same view model the renderer used.
    const ColorBarImage bar = drawColorBar(buildViewModel(analysis, view).bar, colorBarScale(w, h));
    const ColorBarPlacement place = placeColorBar(bar, w, h);
    ASSERT_TRUE(place.visible);
    const int x = place.x + (bar.bar_x0 + bar.bar_x1) / 2;
    EXPECT_TRUE(near(pic.at(x, place.y + bar.bar_y0), toRgb8(viridis(1.0)), 1));
    EXPECT_TRUE(near(pic.at(x, place.y + bar.bar_y1 - 1), toRgb8(viridis(0.0)), 1));
    // The limit's tick is white across the gradient.
    EXPECT_TRUE(near(pic.at(x, place.y + bar.threshold_y), {255, 255, 255}, 1));
}

// The fold scene's analysis with its one site in the top-right cell, where the bar would go; with
// no ground map the highlight is that cell alone.
GridAnalysis withTopRightPick(const Scene& scene) {
    GridAnalysis analysis = analyzeScene(scene, foldOptions());
    LandingSite best;
    best.rank = 1;
    best.row = 0;
    best.col = kCols - 1;
    best.centroid = analysis.cell(best.row, best.col).centroid;
    best.ground = analysis.ground.toGround(best.centroid);
    analysis.sites = {best};
    analysis.map = GroundMap();
    return analysis;
}

TEST_F(OffscreenRender, TopPicksShowAndTheColourBarKeepsOffThem) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = withTopRightPick(scene);
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.color = ColorMode::TopPicks;
    const int w = 3 * kW, h = 3 * kH;  // every cell 60 x 60 pixels
    const Picture pic = render(view, w, h);
    EXPECT_TRUE(near(pic.at(w - 30, 30), toRgb8(kPickColors[0]), 2));
    // Another cell is dimmed.
    EXPECT_TRUE(near(pic.at(30, 30 + 60), toRgb8(kDimmedColor), 2));
    // The bar went to the bottom-right corner instead: its panel darkens what is there.
    const ColorBarImage bar = drawColorBar(buildViewModel(analysis, view).bar, colorBarScale(w, h));
    const Rgb8 corner = pic.at(w - kColorBarMargin - 2, h - kColorBarMargin - 2);
    const Rgb8 dimmed = toRgb8(kDimmedColor);
    EXPECT_LT(corner.g, dimmed.g - 20) << "no panel in the bottom-right corner";
    EXPECT_LT(bar.image.height + 2 * kColorBarMargin, h);
}

// Issue 10: the viewer's status bar lies over the bottom of the view; the legend, pushed off the
// top-right corner by the pick, went under it to the bottom-right. Told what is covered, it takes
// the top-left corner instead.
TEST_F(OffscreenRender, TheColourBarKeepsOutOfWhatTheCallerCovers) {
    const Scene scene = foldScene(false);
    renderer_->setScene(scene, withTopRightPick(scene));
    ViewState view;
    view.color = ColorMode::TopPicks;
    const int w = 3 * kW, h = 3 * kH;
    const Rgb8 dimmed = toRgb8(kDimmedColor);
    const Rgb8 top_left_before = render(view, w, h).at(kColorBarMargin + 2, kColorBarMargin + 2);
    const WindowRect status_bar[] = {{0.0f, h - 40.0f, static_cast<float>(w), static_cast<float>(h)}};
    const Picture pic = render(view, w, h, status_bar);
    // The bar's panel darkens the top-left corner now, and no longer the bottom-right.
    const Rgb8 top_left = pic.at(kColorBarMargin + 2, kColorBarMargin + 2);
    const Rgb8 bottom_right = pic.at(w - kColorBarMargin - 2, h - kColorBarMargin - 2);
    EXPECT_TRUE(near(top_left_before, dimmed, 2)) << "the top-left cell is dimmed when nothing is covered";
    EXPECT_LT(top_left.g, dimmed.g - 20) << "no panel in the top-left corner";
    EXPECT_TRUE(near(bottom_right, dimmed, 2)) << "the bar is still under the status bar";
}

// The site of the ring tests: on the flat ground 3 m below the camera, at image point (40, 60)
// (continuous pixel coordinates: pixel (i, j) spans [j, j + 1) x [i, i + 1)).
GridAnalysis withFlatSite(const Scene& scene) {
    GridAnalysis analysis = analyzeScene(scene, foldOptions());
    const Eigen::Vector3d on_ground((40.0 - kCx) / kF * kHeight, (60.0 - kCy) / kF * kHeight, kHeight);
    LandingSite site;
    site.rank = 1;
    site.row = 3;
    site.col = 2;
    site.centroid = on_ground;
    site.ground = analysis.ground.toGround(on_ground);
    analysis.sites = {site};
    return analysis;
}

bool isDark(Rgb8 c) { return c.r < 60 && c.g < 60 && c.b < 60; }

// Along the row or column through (x, y), from `from` to `to` pixels off it: does a pixel within
// `band` of the ring's `radius` have the medal colour, with dark outline pixels both sides?
::testing::AssertionResult ringCrossing(const Picture& pic, int cx, int cy, int dx, int dy, double radius,
                                        Rgb8 medal) {
    bool coloured = false, dark_inside = false, dark_outside = false;
    for (int d = static_cast<int>(radius) - 6; d <= static_cast<int>(radius) + 6; ++d) {
        const Rgb8 c = pic.at(cx + d * dx, cy + d * dy);
        const double off = d + 0.5 - radius;  // the pixel's centre from the ring line
        if (std::abs(off) <= 1.5 && near(c, medal, 2)) coloured = true;
        if (isDark(c) && off < 0) dark_inside = true;
        if (isDark(c) && off > 0) dark_outside = true;
    }
    if (coloured && dark_inside && dark_outside) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "direction (" << dx << "," << dy << "): medal " << coloured
                                         << ", outline inside " << dark_inside << ", outside " << dark_outside;
}

TEST_F(OffscreenRender, TopPicksDrawTheVehicleDiscAsARingIn2D) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = withFlatSite(scene);
    ASSERT_TRUE(analysis.ground.valid);
    ASSERT_TRUE(analysis.camera.valid);
    ASSERT_NEAR(analysis.ground.camera_height_m, kHeight, 0.01);
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.color = ColorMode::TopPicks;
    view.show_color_bar = false;
    const int w = 3 * kW, h = 3 * kH;
    const Picture pic = render(view, w, h);
    // The disc of 0.5 m 3 m away is 160 x 0.5 / 3 = 26.7 image pixels across, 80 window pixels
    // at this scale, about window (120, 180).
    const double radius = 3.0 * kF * 0.5 / kHeight;
    const Rgb8 medal = toRgb8(kPickColors[0]);
    EXPECT_TRUE(ringCrossing(pic, 120, 180, 1, 0, radius, medal));
    EXPECT_TRUE(ringCrossing(pic, 120, 180, -1, 0, radius, medal));
    EXPECT_TRUE(ringCrossing(pic, 120, 180, 0, 1, radius, medal));
    EXPECT_TRUE(ringCrossing(pic, 120, 180, 0, -1, radius, medal));
    // Inside, the safe cells under the disc are tinted in the medal colour (over the uniform grey
    // image, the colour itself); the ring's dark edges keep it apart from them.
    EXPECT_TRUE(near(pic.at(120 + 10, 180 + 10), medal, 2));
    // The rank beside it, up and right: a dark panel holding the digit in the medal colour.
    std::vector<WindowPoint> ring;
    for (int k = 0; k < 48; ++k)
        ring.push_back({static_cast<float>(120 + radius * std::cos(2 * kPi * k / 48)),
                        static_cast<float>(180 + radius * std::sin(2 * kPi * k / 48))});
    const RgbaImage label = drawRankLabel(1, kPickColors[0], rankLabelScale(w, h));
    const WindowPoint at = placeRankLabel(ring, label.width, label.height, w, h).value();
    const int lx = static_cast<int>(std::lround(at.x)), ly = static_cast<int>(std::lround(at.y));
    int digit = 0;
    for (int y = ly + 1; y < ly + label.height - 1; ++y)
        for (int x = lx + 1; x < lx + label.width - 1; ++x) digit += near(pic.at(x, y), medal, 2);
    EXPECT_GT(digit, 20) << "no '1' in the medal colour at " << lx << "," << ly;
    EXPECT_TRUE(isDark(pic.at(lx + 1, ly + 1)));
}

TEST_F(OffscreenRender, TopPicksRingIn3DIsLiftedOverTheCloud) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = withFlatSite(scene);
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.mode = ViewMode::View3D;
    view.color = ColorMode::TopPicks;
    view.show_color_bar = false;
    view.show_planes = false;  // the grey cloud alone under the ring
    view.camera = fitCameraToScene(scene, static_cast<float>(kW) / kH);
    view.camera.pitch = 20.0f;  // obliquely, so that a ring at the cloud's depth would be hidden
    const int w = 3 * kW, h = 3 * kH;
    const ViewModel model = buildViewModel(analysis, view);
    ASSERT_EQ(model.rings.size(), 1u);
    EXPECT_GT(model.rings[0].lift_m, 0.0);
    const glm::mat4 m = projectionMatrix(view.camera, static_cast<float>(w) / h) * viewMatrix(view.camera);
    Picture pic = render(view, w, h);
    const Rgb8 medal = toRgb8(kPickColors[0]);
    int shown = 0;
    for (int k = 0; k < 48; k += 6) {
        const Eigen::Vector3d& p = model.rings[0].points[k];
        const glm::vec4 c = m * glm::vec4(p.x(), p.y(), p.z(), 1.0);
        const int x = static_cast<int>((c.x / c.w * 0.5 + 0.5) * w), y = static_cast<int>((0.5 - c.y / c.w * 0.5) * h);
        shown += near(pic.at(x, y), medal, 2);
    }
    EXPECT_EQ(shown, 8) << "ring points hidden or misplaced";
    // With the planes on, the ring still shows over them.
    view.show_planes = true;
    pic = render(view, w, h);
    const glm::vec4 c = m * glm::vec4(model.rings[0].points[12].x(), model.rings[0].points[12].y(),
                                      model.rings[0].points[12].z(), 1.0);
    EXPECT_TRUE(near(pic.at(static_cast<int>((c.x / c.w * 0.5 + 0.5) * w),
                            static_cast<int>((0.5 - c.y / c.w * 0.5) * h)), medal, 2));
}

TEST_F(OffscreenRender, ThreeDPlanesTakeTheColourModeAndHideWithB) {
    const Scene scene = foldScene(false);
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.mode = ViewMode::View3D;
    view.color = ColorMode::Threshold;
    view.show_color_bar = false;
    view.camera = fitCameraToScene(scene, static_cast<float>(kW) / kH);
    // Project the centroid of a safe and of an unsafe cell with GLM.
    const glm::mat4 m = projectionMatrix(view.camera, static_cast<float>(kW) / kH) *
                        viewMatrix(view.camera);
    auto pixelOf = [&](const Eigen::Vector3d& p) {
        const glm::vec4 c = m * glm::vec4(p.x(), p.y(), p.z(), 1.0);
        return std::pair<int, int>{static_cast<int>((c.x / c.w * 0.5 + 0.5) * kW),
                                   static_cast<int>((0.5 - c.y / c.w * 0.5) * kH)};
    };
    const auto [sx, sy] = pixelOf(analysis.cell(2, 1).centroid);
    const auto [ux, uy] = pixelOf(analysis.cell(2, 6).centroid);
    Picture pic = render(view);
    EXPECT_TRUE(near(pic.at(sx, sy), toRgb8(kSafeColor), 2));
    EXPECT_TRUE(near(pic.at(ux, uy), toRgb8(kUnsafeColor), 2));
    view.show_planes = false;
    pic = render(view);
    EXPECT_TRUE(near(pic.at(sx, sy), {128, 128, 128}, 2));  // the grey cloud under the plane
}

// A cloud of a few coloured points and a hand-made 2 x 2 analysis without planes.
struct PointsFixture {
    Scene scene;
    GridAnalysis analysis;
};

PointsFixture fourPoints() {
    PointsFixture f;
    f.scene.image = Image(4, 4);
    const float xyz[4][3] = {{-0.4f, -0.3f, 3.0f}, {0.5f, -0.2f, 3.5f}, {-0.3f, 0.4f, 2.5f},
                             {0.35f, 0.3f, 4.0f}};
    const int rgb[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
    for (int k = 0; k < 4; ++k) {
        Point p;
        p.x = xyz[k][0];
        p.y = xyz[k][1];
        p.z = xyz[k][2];
        p.r = static_cast<float>(rgb[k][0]);
        p.g = static_cast<float>(rgb[k][1]);
        p.b = static_cast<float>(rgb[k][2]);
        p.i = (k / 2) * 2;  // point k in cell (k / 2, k % 2)
        p.j = (k % 2) * 2;
        f.scene.points.push_back(p);
    }
    f.analysis.options.rows = 2;
    f.analysis.options.cols = 2;
    f.analysis.cells.resize(4);
    return f;
}

CameraPose testPose() {
    CameraPose pose;
    pose.x = 0.1f;
    pose.y = -0.05f;
    pose.z = 3.2f;
    pose.roll = 8.0f;
    pose.pitch = -12.0f;
    pose.yaw = 15.0f;
    pose.pivot_x = 0.05f;
    pose.pivot_y = 0.05f;
    pose.pivot_z = 3.2f;
    return pose;
}

// The 3D view from testPose() with points `point_size` wide and no colour bar over them.
ViewState pointsIn3D(float point_size) {
    ViewState view;
    view.mode = ViewMode::View3D;
    view.show_color_bar = false;
    view.point_size = point_size;
    view.camera = testPose();
    return view;
}

// The thesis's projection of a point, composed here with GLM calls of its own.
std::pair<float, float> projectIndependently(const CameraPose& pose, const Point& p, int w, int h) {
    glm::mat4 view(1.0f);
    view = glm::scale(view, glm::vec3(1, -1, -1));
    view = glm::translate(view, glm::vec3(pose.x, pose.y, pose.z));
    view = glm::rotate(view, glm::radians(pose.pitch), glm::vec3(1, 0, 0));
    view = glm::rotate(view, glm::radians(pose.yaw), glm::vec3(0, 1, 0));
    view = glm::rotate(view, glm::radians(pose.roll), glm::vec3(0, 0, 1));
    view = glm::translate(view, -glm::vec3(pose.pivot_x, pose.pivot_y, pose.pivot_z));
    const glm::mat4 proj = glm::perspective(glm::radians(pose.fov_deg), float(w) / h, 0.01f, 1000.0f);
    const glm::vec4 c = proj * view * glm::vec4(p.x, p.y, p.z, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * w, (0.5f - c.y / c.w * 0.5f) * h};
}

TEST_F(OffscreenRender, ThreeDPutsEachPointWhereTheProjectionSays) {
    const PointsFixture f = fourPoints();
    renderer_->setScene(f.scene, f.analysis);
    ViewState view = pointsIn3D(5.0f);
    const int w = 200, h = 150;
    const Picture pic = render(view, w, h);
    for (const Point& p : f.scene.points) {
        const auto [x, y] = projectIndependently(view.camera, p, w, h);
        ASSERT_GT(x, 5.0f);
        ASSERT_LT(x, w - 5.0f);
        const Rgb8 want = {static_cast<int>(p.r), static_cast<int>(p.g), static_cast<int>(p.b)};
        EXPECT_TRUE(near(pic.at(static_cast<int>(x), static_cast<int>(y)), want, 1))
            << "point at " << x << "," << y;
        // Five pixels wide: eight pixels off is background again.
        const Rgb8 bg = {static_cast<int>(std::lround(kBackground[0] * 255)),
                         static_cast<int>(std::lround(kBackground[1] * 255)),
                         static_cast<int>(std::lround(kBackground[2] * 255))};
        EXPECT_TRUE(near(pic.at(static_cast<int>(x) + 8, static_cast<int>(y)), bg, 1));
    }
}

TEST_F(OffscreenRender, PointBudgetDrawsAnEvenSubsample) {
    const PointsFixture f = fourPoints();  // one point a cell, cells in row-major order
    renderer_->setScene(f.scene, f.analysis);
    ViewState view = pointsIn3D(5.0f);
    view.max_points = 2;  // every second point: cells 0 and 2 (red, blue), not 1 and 3
    const int w = 200, h = 150;
    const Picture pic = render(view, w, h);
    for (int k = 0; k < 4; ++k) {
        const Point& p = f.scene.points[k];
        const auto [x, y] = projectIndependently(view.camera, p, w, h);
        const Rgb8 colour = {static_cast<int>(p.r), static_cast<int>(p.g), static_cast<int>(p.b)};
        EXPECT_EQ(near(pic.at(static_cast<int>(x), static_cast<int>(y)), colour, 1), k % 2 == 0)
            << "point " << k;
    }
}

TEST_F(OffscreenRender, OrthographicToggleChangesWhereOffCentrePointsLand) {
    const PointsFixture f = fourPoints();
    renderer_->setScene(f.scene, f.analysis);
    ViewState view = pointsIn3D(3.0f);
    view.camera.perspective = false;
    const int w = 200, h = 150;
    const Picture pic = render(view, w, h);
    const glm::mat4 m = projectionMatrix(view.camera, float(w) / h) * viewMatrix(view.camera);
    // The far yellow point: orthographic keeps it where a parallel projection puts it.
    const Point& p = f.scene.points[3];
    const glm::vec4 c = m * glm::vec4(p.x, p.y, p.z, 1.0f);
    EXPECT_NEAR(c.w, 1.0f, 1e-6);  // no perspective divide
    const int x = static_cast<int>((c.x * 0.5f + 0.5f) * w), y = static_cast<int>((0.5f - c.y * 0.5f) * h);
    EXPECT_TRUE(near(pic.at(x, y), {255, 255, 0}, 1));
}

TEST_F(OffscreenRender, PickIn2DGivesTheCellUnderThePixel) {
    const Scene scene = foldScene(false);
    renderer_->setScene(scene, analyzeScene(scene, foldOptions()));
    ViewState view;
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kCols; ++c) {
            const std::optional<CellId> hit = renderer_->pick(view, kW, kH, cellCentreX(c), cellCentreY(r));
            ASSERT_TRUE(hit.has_value());
            EXPECT_EQ(*hit, (CellId{r, c}));
        }
    // Cell edges: pixel 19 is column 0, pixel 20 column 1.
    EXPECT_EQ(renderer_->pick(view, kW, kH, 19, 0), (CellId{0, 0}));
    EXPECT_EQ(renderer_->pick(view, kW, kH, 20, 0), (CellId{0, 1}));
    EXPECT_EQ(renderer_->pick(view, kW, kH, kW - 1, kH - 1), (CellId{kRows - 1, kCols - 1}));
    // In a wider viewport the margins hold no cell.
    EXPECT_FALSE(renderer_->pick(view, kW + 100, kH, 10, kH / 2).has_value());
    EXPECT_EQ(renderer_->pick(view, kW + 100, kH, 50 + cellCentreX(3), cellCentreY(1)), (CellId{1, 3}));
    EXPECT_FALSE(renderer_->pick(view, kW, kH, -1, 3).has_value());
    EXPECT_FALSE(renderer_->pick(view, kW, kH, kW, 3).has_value());
}

TEST_F(OffscreenRender, PickLeavesTheDrawingFramebufferBound) {
    const Scene scene = foldScene(false);
    renderer_->setScene(scene, analyzeScene(scene, foldOptions()));
    context_->bind();
    renderer_->pick(ViewState{}, kW, kH, 5, 5);
    GLint bound = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(static_cast<unsigned>(bound), context_->framebuffer());
    EXPECT_EQ(viewport[2], kW);
    EXPECT_EQ(viewport[3], kH);
}

// Two planes facing the eye (pose zero looks along +z): a small one `near_z` away, a large one
// behind it. Cell 0 is the small plane unless `swap`.
GridAnalysis twoPlanes(float small_z, float large_z) {
    GridAnalysis a;
    a.options.rows = 1;
    a.options.cols = 2;
    a.cells.resize(2);
    auto square = [](CellResult& c, double half, double z) {
        c.has_plane = true;
        c.centroid = {0, 0, z};
        c.corners = {Eigen::Vector3d(-half, -half, z), Eigen::Vector3d(half, -half, z),
                     Eigen::Vector3d(half, half, z), Eigen::Vector3d(-half, half, z)};
    };
    square(a.cells[0], 0.5, small_z);
    square(a.cells[1], 1.5, large_z);
    a.cells[1].col = 1;
    return a;
}

TEST_F(OffscreenRender, PickIn3DHonoursOcclusion) {
    Scene scene;
    scene.image = Image(2, 1);
    ViewState view;
    view.mode = ViewMode::View3D;
    view.camera = CameraPose{};
    const int w = 120, h = 120;
    // At the centre both planes cover the pixel: the nearer wins, whichever cell it is and
    // whichever is drawn first.
    renderer_->setScene(scene, twoPlanes(2.0f, 4.0f));
    EXPECT_EQ(renderer_->pick(view, w, h, w / 2, h / 2), (CellId{0, 0}));
    renderer_->setScene(scene, twoPlanes(6.0f, 4.0f));  // the small plane now behind the large
    EXPECT_EQ(renderer_->pick(view, w, h, w / 2, h / 2), (CellId{0, 1}));
    // Off centre, only the large plane is there (tan 0.3 is past the small one's 0.25 at z = 2).
    renderer_->setScene(scene, twoPlanes(2.0f, 4.0f));
    const float edge = 0.3f / std::tan(glm::radians(22.5f));
    const int x = static_cast<int>((edge * 0.5f + 0.5f) * w);
    EXPECT_EQ(renderer_->pick(view, w, h, x, h / 2), (CellId{0, 1}));
    // Hidden planes (key B) cannot be picked.
    view.show_planes = false;
    EXPECT_FALSE(renderer_->pick(view, w, h, w / 2, h / 2).has_value());
}

TEST_F(OffscreenRender, NearerPlaneIsAlsoTheOneDrawn) {
    Scene scene;
    scene.image = Image(2, 1);
    GridAnalysis a = twoPlanes(6.0f, 4.0f);  // cell 0 (small) behind cell 1 (large)
    a.cells[0].verdict = Verdict::Safe;
    a.cells[1].verdict = Verdict::Unsafe;
    renderer_->setScene(scene, a);
    ViewState view;
    view.mode = ViewMode::View3D;
    view.camera = CameraPose{};
    view.show_color_bar = false;
    const Picture pic = render(view, 120, 120);
    EXPECT_TRUE(near(pic.at(60, 60), toRgb8(kUnsafeColor), 2));
}

TEST_F(OffscreenRender, PickIn3DFindsAPointsCellWithinThreePixels) {
    const PointsFixture f = fourPoints();
    renderer_->setScene(f.scene, f.analysis);
    ViewState view;
    view.mode = ViewMode::View3D;
    view.point_size = 1.0f;
    view.camera = testPose();
    const int w = 200, h = 150;
    for (int k = 0; k < 4; ++k) {
        const auto [x, y] = projectIndependently(view.camera, f.scene.points[k], w, h);
        const CellId want{k / 2, k % 2};
        EXPECT_EQ(renderer_->pick(view, w, h, static_cast<int>(x), static_cast<int>(y)), want);
        EXPECT_EQ(renderer_->pick(view, w, h, static_cast<int>(x) + 2, static_cast<int>(y) - 2), want);
        EXPECT_FALSE(renderer_->pick(view, w, h, static_cast<int>(x) + 12, static_cast<int>(y)).has_value());
    }
}

// The window pixels of fold-scene cell (row, col) (20 x 20 image pixels) where `rect` shows the image.
struct PixelBox {
    float x0, y0, x1, y1;
};
PixelBox cellBox(const Renderer::ImageRect& rect, int row, int col) {
    const float sx = rect.width / kW, sy = rect.height / kH;
    return {rect.x + col * 20 * sx, rect.y + row * 20 * sy, rect.x + (col + 1) * 20 * sx,
            rect.y + (row + 1) * 20 * sy};
}

// The pixels (x, y) where two pictures of one size differ by more than a few levels.
std::vector<std::pair<int, int>> changedPixels(const Picture& a, const Picture& b, int width, int height) {
    std::vector<std::pair<int, int>> changed;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (!near(a.at(x, y), b.at(x, y), 3)) changed.emplace_back(x, y);
    return changed;
}

// How many of the changed pixels lie outside `box` grown by `allowance` pixels each side (a pixel
// counts by its centre).
int outside(const std::vector<std::pair<int, int>>& pixels, const PixelBox& box, float allowance) {
    int n = 0;
    for (const auto& [x, y] : pixels) {
        const float cx = x + 0.5f, cy = y + 0.5f;
        n += cx < box.x0 - allowance || cx > box.x1 + allowance || cy < box.y0 - allowance || cy > box.y1 + allowance;
    }
    return n;
}

// The 2D overlay is drawn through the reference camera's own projection: a selected cell's points
// and plane land on that cell's pixels, zoomed or not, wherever the 3D camera was left.
TEST_F(OffscreenRender, OverlayIn2DLiesOnTheSelectedCellsPixelsWhateverThe3DCamera) {
    const Scene scene = foldScene(true);  // the points carry their pixel's colour
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    ASSERT_TRUE(analysis.camera.valid);
    ASSERT_TRUE(analysis.cell(2, 1).has_plane);
    renderer_->setScene(scene, analysis);
    const int w = 240, h = 150;  // scale 1.25, 20 px of margin either side
    ViewState view;
    view.show_color_bar = false;
    view.tint_opacity = 0.0f;
    view.selection = {{2, 1}};
    for (const ImageView& image : {ImageView{}, ImageView{2.5f, 0.75f, 0.2f}}) {
        view.image = image;
        view.overlay3d = false;
        const Picture bare = render(view, w, h);
        view.overlay3d = true;
        view.camera = CameraPose{};
        const Picture overlaid = render(view, w, h);
        const std::vector<std::pair<int, int>> drawn = changedPixels(bare, overlaid, w, h);
        const PixelBox box = cellBox(renderer_->imageRect(w, h, image), 2, 1);
        // The plane covers the cell (its points' extent, half a pixel in from each edge) inside the
        // selection's frame, which is drawn over it.
        const float inner_area = (box.x1 - box.x0 - 2 * kSelectionFramePx) * (box.y1 - box.y0 - 2 * kSelectionFramePx);
        EXPECT_GT(static_cast<float>(drawn.size()), 0.8f * inner_area) << "zoom " << image.zoom;
        // Every drawn pixel is in the cell, give or take one pixel for a 2-pixel point on its edge.
        EXPECT_EQ(outside(drawn, box, 1.0f), 0) << "zoom " << image.zoom << ", cell box (" << box.x0 << ", "
                                                 << box.y0 << ") - (" << box.x1 << ", " << box.y1 << ")";
        // The 3D camera turned and moved: the 2D overlay stays where it was, pixel for pixel.
        view.camera = testPose();
        view.camera.yaw = 70.0f;
        view.camera.z = 12.0f;
        const Picture turned = render(view, w, h);
        EXPECT_TRUE(changedPixels(overlaid, turned, w, h).empty()) << "zoom " << image.zoom;
    }
}

// On the steep side a plane's patch is the rectangle the points span on the tilted plane, which in
// perspective reaches a few pixels past the cell's rows at its near edge; it stays within a fifth
// of a cell, where the 3D camera's projection put it two cells away.
TEST_F(OffscreenRender, OverlayOfASteepCellStaysOnItsCell) {
    const Scene scene = foldScene(true);
    const GridAnalysis analysis = analyzeScene(scene, foldOptions());
    ASSERT_TRUE(analysis.cell(3, 6).has_plane);
    renderer_->setScene(scene, analysis);
    ViewState view;
    view.show_color_bar = false;
    view.tint_opacity = 0.0f;
    view.selection = {{3, 6}};
    view.camera = testPose();  // wherever the 3D camera is
    view.overlay3d = false;
    const Picture bare = render(view);
    view.overlay3d = true;
    const std::vector<std::pair<int, int>> drawn = changedPixels(bare, render(view), kW, kH);
    const PixelBox box = cellBox(renderer_->imageRect(kW, kH), 3, 6);
    // Most of the cell inside the selection's frame (14 x 14 pixels), which is drawn over it.
    EXPECT_GT(drawn.size(), 160u);
    EXPECT_EQ(outside(drawn, box, 4.0f), 0);
}

// Without a camera model (the four points below are too few to fit one) there is nowhere true to
// put the overlay: the 2D view is drawn without it.
TEST_F(OffscreenRender, OverlayIsNotDrawnWithoutACameraModel) {
    const PointsFixture f = fourPoints();
    ASSERT_FALSE(f.analysis.camera.valid);
    renderer_->setScene(f.scene, f.analysis);
    ViewState view;
    view.show_color_bar = false;
    view.point_size = 5.0f;
    view.camera = testPose();
    view.selection = {{1, 1}};
    const int w = 200, h = 150;
    const Picture with_overlay = render(view, w, h);
    view.overlay3d = false;
    EXPECT_TRUE(changedPixels(with_overlay, render(view, w, h), w, h).empty());
}

// The pixels near `colour` in a picture, and their bounding box.
struct ColourRegion {
    int count = 0;
    int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
};
ColourRegion regionOf(const Picture& pic, int width, int height, Rgb8 colour) {
    ColourRegion r;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (near(pic.at(x, y), colour, 2)) {
                ++r.count;
                r.x0 = std::min(r.x0, x);
                r.y0 = std::min(r.y0, y);
                r.x1 = std::max(r.x1, x);
                r.y1 = std::max(r.y1, y);
            }
    return r;
}

// Zoomed, a cell is drawn larger, where ImageView says, and picking finds the cells where they
// are now drawn.
TEST_F(OffscreenRender, AZoomedTwoDViewShowsACellLargerAndPicksWhereItIsDrawn) {
    const Scene scene = foldScene(false);
    renderer_->setScene(scene, analyzeScene(scene, foldOptions()));
    ViewState view;
    view.show_color_bar = false;
    view.overlay3d = false;
    view.selection = {{2, 3}};
    // A selected cell is framed in white, kSelectionFramePx window pixels wide at any zoom.
    const Rgb8 selected = toRgb8(kSelectedColor);
    const int frame = static_cast<int>(kSelectionFramePx);
    const ColourRegion fitted = regionOf(render(view), kW, kH, selected);
    EXPECT_EQ(fitted.count, 20 * 20 - (20 - 2 * frame) * (20 - 2 * frame));
    // Three notches about the cell's centre (70, 50): zoom 1.25^3 = 1.95, the cell 39 pixels wide.
    view.image = zoomImageAbout(ImageView{}, renderer_->imageRect(kW, kH), 1.953125f, 70.0f, 50.0f);
    const ColourRegion zoomed = regionOf(render(view), kW, kH, selected);
    const PixelBox box = cellBox(renderer_->imageRect(kW, kH, view.image), 2, 3);
    const double side = 20 * 1.953125;
    EXPECT_NEAR(zoomed.count, side * side - (side - 2 * frame) * (side - 2 * frame), 2 * side);
    EXPECT_NEAR(zoomed.x0, box.x0, 1.0);
    EXPECT_NEAR(zoomed.x1 + 1, box.x1, 1.0);
    EXPECT_NEAR(zoomed.y0, box.y0, 1.0);
    EXPECT_NEAR(zoomed.y1 + 1, box.y1, 1.0);
    // The cell's centre stayed under the cursor, and the picks follow the zoom and a pan.
    EXPECT_NEAR(0.5f * (box.x0 + box.x1), 70.0f, 0.5f);
    view.image = panImage(view.image, renderer_->imageRect(kW, kH), -30.0f, 10.0f);
    const Renderer::ImageRect shown = renderer_->imageRect(kW, kH, view.image);
    int picked = 0;
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kCols; ++c) {
            const PixelBox cell = cellBox(shown, r, c);
            const int x = static_cast<int>(0.5f * (cell.x0 + cell.x1)), y = static_cast<int>(0.5f * (cell.y0 + cell.y1));
            if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
            EXPECT_EQ(renderer_->pick(view, kW, kH, x, y), (CellId{r, c})) << "at " << x << ", " << y;
            ++picked;
        }
    EXPECT_GE(picked, 6);
    // Window pixel (0, 10) shows cell (0, 0) at zoom 1; zoomed and panned, image pixel (50, 25):
    // cell (1, 2).
    EXPECT_EQ(renderer_->pick(view, kW, kH, 0, 10), (CellId{1, 2}));
}

TEST_F(OffscreenRender, DrawWithoutASceneClearsToTheBackground) {
    ViewState view;
    const Picture pic = render(view, 10, 10);
    EXPECT_TRUE(near(pic.at(5, 5), toRgb8({kBackground[0], kBackground[1], kBackground[2], 1}), 1));
    EXPECT_FALSE(renderer_->hasScene());
    EXPECT_FALSE(renderer_->pick(view, 10, 10, 5, 5).has_value());
}

TEST_F(OffscreenRender, MissingShaderFolderIsAnErrorNamingTheFile) {
    try {
        Renderer bad("/nonexistent/shaders");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/shaders/cell.vert"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("LANDSITE_SHADER_DIR"), std::string::npos) << e.what();
    }
}

// A shader folder given replaces the built-in text: a fragment shader broken there is the one the
// error names.
TEST_F(OffscreenRender, AShaderFolderReplacesTheBuiltInShaders) {
    test::TempFolder dir;
    for (const auto& entry : std::filesystem::directory_iterator(LANDSITE_SOURCE_DIR "/shaders"))
        std::filesystem::copy_file(entry.path(), dir / entry.path().filename().string());
    Renderer same(dir.path());
    std::ofstream(dir / "cell2d.frag", std::ios::trunc) << "#version 330 core\nnot glsl\n";
    try {
        Renderer broken(dir.path());
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find((dir / "cell2d.frag").string() + " does not compile"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace landsite
