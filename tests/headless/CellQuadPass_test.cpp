// The cells' quads drawn alone: the 2D view's tinted image and the 3D view's planes, read back.
#include "CellQuadPass.h"

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "PixelTest.h"
#include "common/ColorDistance.h"
#include "common/TwoCellView.h"
#include "landsite/analysis/GridAnalysis.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

constexpr Rgba kRed{1.0f, 0.0f, 0.0f, 1.0f};
using test::kBlack;

// A 40 x 20 grey image of two 20 x 20 cells, cell 0 tinted red at full alpha, cell 1 untinted.
Scene greyImage() {
    Scene scene;
    scene.image = Image(40, 20);
    for (auto& v : scene.image.rgb) v = 128;
    return scene;
}

ViewModel twoCells() { return test::twoCellView(20, kRed, Rgba{0.0f, 0.0f, 1.0f, 0.0f}); }

class CellQuadPassTest : public test::PassTest {};

TEST_F(CellQuadPassTest, BelowTheFullTintTheImageShowsThroughAtItsStrength) {
    const Scene scene = greyImage();
    const SceneBuffers buffers(scene, 1, 2);
    CellQuadPass pass(std::nullopt);
    ViewState view;
    view.tint_opacity = 0.5f * kFullTint;
    clear(40, 20, kBlack);
    pass.drawImage(twoCells(), view, placeImage(40, 20, 40, 20), buffers, windowProjection(40, 20),
                   PassOutput::Colours);
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(10, 10), {192, 64, 64}, 2));  // half way from grey to red
    EXPECT_TRUE(near(pic.at(30, 10), {128, 128, 128}, 1));  // no tint: the image itself
    // The cell's one-pixel outline is a darker red (0.3 of its linear light: 149), as far in.
    EXPECT_TRUE(near(pic.at(0, 10), {139, 64, 64}, 3));
}

// A photo-like image of `cells` 20 x 20 cells side by side: `base` with a texture of +-`amplitude`
// levels (a fixed hash of the pixel, so the same picture every run) that changes brightness only,
// as grass blades or a table's grain do.
Scene texturedImage(int cells, Rgb8 base, int amplitude) {
    Scene scene;
    scene.image = Image(20 * cells, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20 * cells; ++x) {
            std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u;
            h = (h ^ (h >> 13)) * 1274126177u;
            const int offset = static_cast<int>(h % static_cast<std::uint32_t>(2 * amplitude + 1)) - amplitude;
            const std::size_t k = scene.image.sampleIndex(y, x);
            scene.image.rgb[k] = static_cast<std::uint16_t>(std::clamp(base.r + offset, 0, 255));
            scene.image.rgb[k + 1] = static_cast<std::uint16_t>(std::clamp(base.g + offset, 0, 255));
            scene.image.rgb[k + 2] = static_cast<std::uint16_t>(std::clamp(base.b + offset, 0, 255));
        }
    return scene;
}

ViewModel cellsIn(std::initializer_list<Rgba> fills) {
    ViewModel model;
    model.rows = 1;
    model.cols = static_cast<int>(fills.size());
    for (const Rgba& fill : fills) {
        CellView cell;
        cell.index = static_cast<int>(model.cells.size());
        cell.id = {0, cell.index};
        cell.pixels = {20 * cell.index, 20 * cell.index + 20, 0, 20};
        cell.fill = fill;
        model.cells.push_back(cell);
    }
    return model;
}

test::Srgb srgbOf(Rgb8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0}; }

// The mean colour of the pixels of cell `index` inside its outline, and the pixel at its centre.
struct CellColours {
    test::Srgb mean{}, centre{};
};
CellColours coloursOfCell(const test::Picture& pic, int index) {
    CellColours out;
    for (int y = 2; y < 18; ++y)
        for (int x = 20 * index + 2; x < 20 * index + 18; ++x) {
            const test::Srgb c = srgbOf(pic.at(x, y));
            for (int k = 0; k < 3; ++k) out.mean[k] += c[k] / 256.0;
        }
    out.centre = srgbOf(pic.at(20 * index + 10, 10));
    return out;
}

// The legend's swatches of the threshold mode, as the colour bar draws them.
std::vector<ColorBar::Swatch> thresholdLegend() {
    ViewState view;
    view.color = ColorMode::Threshold;
    return buildViewModel(GridAnalysis{}, view).bar.swatches;
}

// The operator reads a cell's verdict off the legend: at the default tint each verdict as drawn
// over dark grass and over a light table is the legend's swatch. The cell's mean within 2.3 Delta E
// (CIE76), one just-noticeable difference (drawn: 0.2 to 0.9, what the mip level's mean of sRGB
// levels and the shading's curvature leave); any one pixel within 12, the texture the shading
// keeps (drawn: up to 7.4 where the grass is darkest). A plain mix at this tint is 15 to 45 away:
// safe read teal on grass, unsafe salmon on the table.
TEST_F(CellQuadPassTest, EachVerdictAsDrawnOverAPhotoIsItsLegendSwatch) {
    const std::vector<ColorBar::Swatch> legend = thresholdLegend();
    ASSERT_EQ(legend.size(), 3u);
    const ViewModel model = cellsIn({legend[0].color, legend[1].color, legend[2].color});
    const struct {
        const char* name;
        Rgb8 base;
        int amplitude;
    } grounds[] = {{"grass", {52, 96, 38}, 18}, {"table", {206, 182, 150}, 24}};
    for (const auto& ground : grounds) {
        const Scene scene = texturedImage(3, ground.base, ground.amplitude);
        const SceneBuffers buffers(scene, 1, 3);
        CellQuadPass pass(std::nullopt);
        const ViewState view;  // the default tint
        clear(60, 20, kBlack);
        pass.drawImage(model, view, placeImage(60, 20, 60, 20), buffers, windowProjection(60, 20),
                       PassOutput::Colours);
        const test::Picture pic = readBack();
        for (int k = 0; k < 3; ++k) {
            const CellColours drawn = coloursOfCell(pic, k);
            const test::Srgb swatch = test::srgbOf(legend[static_cast<std::size_t>(k)].color);
            EXPECT_LE(test::deltaE76(drawn.mean, swatch), 2.3) << legend[static_cast<std::size_t>(k)].label
                                                               << " over " << ground.name << ", mean";
            EXPECT_LE(test::deltaE76(drawn.centre, swatch), 12.0) << legend[static_cast<std::size_t>(k)].label
                                                                  << " over " << ground.name << ", centre";
        }
    }
}

// Top picks dim the unranked ground: drawn over sunlit straw (ground 23 Delta E from the first
// pick's yellow), it must stay at least 80 Delta E (CIE76) from that yellow, most of the legend's
// 102 between OTHER and 1ST (drawn: 102), while the first pick's own cell is within 2.3 of it. A
// plain mix of the dimming grey at this tint left the straw a khaki 53 from the yellow.
TEST_F(CellQuadPassTest, UnrankedGroundInTopPicksIsFarFromTheFirstPicksColour) {
    ViewModel model = cellsIn({kPickColors[0], kDimmedColor});
    model.cells[0].pick_rank = 1;
    const Scene scene = texturedImage(2, {235, 215, 110}, 16);
    const SceneBuffers buffers(scene, 1, 2);
    CellQuadPass pass(std::nullopt);
    ViewState view;
    view.color = ColorMode::TopPicks;
    clear(40, 20, kBlack);
    pass.drawImage(model, view, placeImage(40, 20, 40, 20), buffers, windowProjection(40, 20),
                   PassOutput::Colours);
    const test::Picture pic = readBack();
    const test::Srgb first = test::srgbOf(kPickColors[0]);
    EXPECT_LE(test::deltaE76(coloursOfCell(pic, 0).mean, first), 2.3);
    EXPECT_GE(test::deltaE76(coloursOfCell(pic, 1).mean, first), 80.0);
    EXPECT_GE(test::deltaE76(coloursOfCell(pic, 1).centre, first), 80.0);
}

// A 40 x 20 image of single black and white pixels in a checkerboard, the untinted 2D view of it.
Scene checkerImage() {
    Scene scene;
    scene.image = Image(40, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 40; ++x)
            for (int c = 0; c < 3; ++c) scene.image.rgb[scene.image.sampleIndex(y, x) + c] = (x + y) % 2 ? 255 : 0;
    return scene;
}

// Zoomed in, each camera pixel is a sharp square (the soft zoom was bilinear magnification);
// nearly fitted, the image is still filtered smoothly.
TEST_F(CellQuadPassTest, StrongMagnificationShowsTheCamerasPixelsSharp) {
    const Scene scene = checkerImage();
    const SceneBuffers buffers(scene, 1, 2);
    CellQuadPass pass(std::nullopt);
    ViewState view;
    view.tint_opacity = 0.0f;
    // The grey levels along the window row through image row 5's centre, the image fitted to w x h.
    auto checkerRow = [&](int w, int h) {
        clear(w, h, kBlack);
        const ImagePlacement image = placeImage(40, 20, w, h);
        pass.drawImage(test::twoCellView(20), view, image, buffers, windowProjection(w, h), PassOutput::Colours);
        const test::Picture pic = readBack();
        std::vector<int> row;
        const int y = static_cast<int>(image.rect.y + 5.5f * image.sy);
        for (int x = 0; x < w; ++x) row.push_back(pic.at(x, y).g);
        return row;
    };
    const std::vector<int> sharp = checkerRow(320, 160);  // 8 window pixels a texel
    int greys = 0;
    for (int x = 2; x < 318; ++x) greys += sharp[x] > 8 && sharp[x] < 247;
    EXPECT_EQ(greys, 0);
    // Texel j covers window columns 8j to 8j + 7, all of them its own colour.
    for (int j = 1; j < 39; ++j)
        for (int x = 8 * j; x < 8 * j + 8; ++x) ASSERT_NEAR(sharp[x], (j + 5) % 2 ? 255 : 0, 8) << "column " << x;

    const std::vector<int> smooth = checkerRow(60, 30);  // 1.5 window pixels a texel
    greys = 0;
    for (int x = 2; x < 58; ++x) greys += smooth[x] > 40 && smooth[x] < 215;
    EXPECT_GT(greys, 10);
}

TEST_F(CellQuadPassTest, APlaneIsDrawnInItsColourWhereTheCameraSeesIt) {
    const Scene scene = greyImage();
    const SceneBuffers buffers(scene, 1, 2);
    CellQuadPass pass(std::nullopt);
    std::vector<CellResult> cells(2);
    cells[0].has_plane = true;
    cells[0].centroid = {0, 0, 2};
    cells[0].corners = {Eigen::Vector3d(-0.25, -0.25, 2), Eigen::Vector3d(0.25, -0.25, 2),
                        Eigen::Vector3d(0.25, 0.25, 2), Eigen::Vector3d(-0.25, 0.25, 2)};
    const std::vector<int> which = {0, 1};
    clear(160, 120, kBlack);
    const CameraPose pose;  // at the origin, looking along +z
    const std::vector<PlanePatch> patches = {{cells[0].corners}, {cells[1].corners}};
    pass.drawPlanes(twoCells(), cells, patches, which, false, pose, buffers, cameraMatrix(pose, 160, 120),
                    PassOutput::Colours);
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(80, 60), {255, 0, 0}, 1));
    // Its outline is darker; outside it nothing was drawn.
    const Rgb8 edge = pic.at(80, 60 - 18);
    EXPECT_TRUE(near(edge, {140, 0, 0}, 3)) << "edge";
    EXPECT_TRUE(near(pic.at(80, 60 - 22), kBlack, 0));
    EXPECT_TRUE(near(pic.at(5, 5), kBlack, 0));
}

}  // namespace
}  // namespace landsite
