// The cells' quads drawn alone: the 2D view's tinted image and the 3D view's planes, read back.
#include "CellQuadPass.h"

#include "PixelTest.h"
#include "common/TwoCellView.h"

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

TEST_F(CellQuadPassTest, TheImageShowsThroughEachCellAtItsTintsStrength) {
    const Scene scene = greyImage();
    const SceneBuffers buffers(scene, 1, 2);
    CellQuadPass pass(std::nullopt);
    ViewState view;
    view.tint_opacity = 0.5f;
    clear(40, 20, kBlack);
    pass.drawImage(twoCells(), view, placeImage(40, 20, 40, 20), buffers, windowProjection(40, 20),
                   PassOutput::Colours);
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(10, 10), {192, 64, 64}, 2));  // half way from grey to red
    EXPECT_TRUE(near(pic.at(30, 10), {128, 128, 128}, 1));  // no tint: the image itself
    // The cell's one-pixel outline is tinted 1.8 times as strongly.
    EXPECT_TRUE(near(pic.at(0, 10), {242, 13, 13}, 3));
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
    pass.drawPlanes(twoCells(), cells, which, false, pose, buffers, cameraMatrix(pose, 160, 120),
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
