// The nearest miss's blocking cells drawn alone: a square of the reason's colour blended over what
// is under it at kMarkAlpha in 2D, and in 3D hidden by what stands nearer.
#include "MarkPass.h"

#include <cmath>

#include "PixelTest.h"
#include "ViewTransforms.h"

namespace landsite {
namespace {

using test::kGrey;
using test::near;
using test::Rgb8;
constexpr int kW = 160, kH = 120;

// One obstruction mark over image pixels (40..60, 30..50) of a 160 x 120 image, and in 3D a
// 0.4 m square 2 m ahead of the camera.
ViewModel oneMark() {
    GroundMark mark;
    mark.color = kObstructionColor;
    mark.has_pixels = true;
    mark.pixels = {Eigen::Vector2d(40, 30), Eigen::Vector2d(60, 30), Eigen::Vector2d(60, 50), Eigen::Vector2d(40, 50)};
    mark.corners = {Eigen::Vector3d(-0.2, -0.2, 2), Eigen::Vector3d(0.2, -0.2, 2), Eigen::Vector3d(0.2, 0.2, 2),
                    Eigen::Vector3d(-0.2, 0.2, 2)};
    ViewModel model;
    model.marks = {mark};
    return model;
}

Rgb8 blendedOverGrey(const Rgba& c) {
    const auto mix = [](float colour) { return static_cast<int>(std::lround(255 * (kMarkAlpha * colour) + (1 - kMarkAlpha) * 128)); };
    return {mix(c.r), mix(c.g), mix(c.b)};
}

class MarkPassTest : public test::PassTest {};

TEST_F(MarkPassTest, TwoDMarksBlendTheirColourOverTheImageInsideTheirSquare) {
    MarkPass pass(std::nullopt);
    clear(kW, kH, kGrey);
    pass.draw2D(oneMark(), placeImage(kW, kH, kW, kH), kW, kH);
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(50, 40), blendedOverGrey(kObstructionColor), 2));
    EXPECT_TRUE(near(pic.at(42, 32), blendedOverGrey(kObstructionColor), 2));
    EXPECT_TRUE(near(pic.at(38, 40), kGrey, 0)) << "outside the square";
    EXPECT_TRUE(near(pic.at(50, 53), kGrey, 0));
}

TEST_F(MarkPassTest, ThreeDMarksAreHiddenByWhatStandsNearer) {
    MarkPass pass(std::nullopt);
    CameraPose pose;  // the eye at the camera, looking along +z
    const glm::mat4 mvp = cameraMatrix(pose, kW, kH);
    clear(kW, kH, kGrey);
    pass.draw3D(oneMark(), mvp);
    EXPECT_TRUE(near(readBack().at(kW / 2, kH / 2), blendedOverGrey(kObstructionColor), 2));
    // A nearer surface already in the depth buffer (the cloud, a plane): the mark stays behind it.
    clear(kW, kH, kGrey);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    pass.draw3D(oneMark(), mvp);
    EXPECT_TRUE(near(readBack().at(kW / 2, kH / 2), kGrey, 0));
}

TEST_F(MarkPassTest, NoMarksDrawNothing) {
    MarkPass pass(std::nullopt);
    clear(kW, kH, kGrey);
    pass.draw2D(ViewModel{}, placeImage(kW, kH, kW, kH), kW, kH);
    pass.draw3D(ViewModel{}, glm::mat4(1.0f));
    EXPECT_TRUE(near(readBack().at(50, 40), kGrey, 0));
}

}  // namespace
}  // namespace landsite
