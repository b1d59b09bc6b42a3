// The top picks' rings drawn alone: the medal-coloured band with its dark edge in 2D, and in 3D
// the faint pass that shows a ring the cloud hides.
#include "RingPass.h"

#include <cmath>

#include "PixelTest.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

using test::kGrey;
constexpr int kW = 160, kH = 120;

// One ring of rank 1 of radius 30 image pixels about pixel (60, 80) of a 160 x 120 image, and the
// a circle of 0.5 m 2 m ahead of the camera for 3D.
ViewModel oneRing() {
    PickRing ring;
    ring.rank = 1;
    ring.color = kPickColors[0];
    for (int k = 0; k < 48; ++k) {
        const double a = 2 * kPi * k / 48;
        ring.pixels.emplace_back(80 + 30 * std::cos(a), 60 + 30 * std::sin(a));
        ring.points.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), 2.0);
    }
    ViewModel model;
    model.rings = {ring};
    return model;
}

bool isDark(Rgb8 c) { return c.r < 40 && c.g < 40 && c.b < 40; }

class RingPassTest : public test::PassTest {};

TEST_F(RingPassTest, TwoDRingsAreAMedalBandOverADarkEdge) {
    RingPass pass(std::nullopt);
    clear(kW, kH, kGrey);
    const std::vector<std::vector<WindowPoint>> windows = pass.draw2D(oneRing(), placeImage(kW, kH, kW, kH), kW, kH);
    const test::Picture pic = readBack();
    // The ring crosses row 60 at window x 110.5 (pixel centres are at + 0.5): 3 pixels of band,
    // a pixel of edge either side, the ground untouched inside and out.
    const Rgb8 medal = test::toRgb8(kPickColors[0]);
    for (int x : {109, 110, 111}) EXPECT_TRUE(near(pic.at(x, 60), medal, 2)) << x;
    EXPECT_TRUE(isDark(pic.at(108, 60)));
    EXPECT_TRUE(isDark(pic.at(112, 60)));
    EXPECT_TRUE(near(pic.at(114, 60), kGrey, 0));
    EXPECT_TRUE(near(pic.at(80, 60), kGrey, 0));
    ASSERT_EQ(windows.size(), 1u);
    ASSERT_EQ(windows[0].size(), 48u);
    EXPECT_FLOAT_EQ(windows[0][0].x, 110.5f);
    EXPECT_FLOAT_EQ(windows[0][0].y, 60.5f);
}

TEST_F(RingPassTest, NoRingsDrawNothing) {
    RingPass pass(std::nullopt);
    clear(kW, kH, kGrey);
    EXPECT_TRUE(pass.draw2D(ViewModel{}, placeImage(kW, kH, kW, kH), kW, kH).empty());
    EXPECT_TRUE(near(readBack().at(110, 60), kGrey, 0));
}

TEST_F(RingPassTest, ThreeDRingsShowInFullWhereNothingHidesThem) {
    RingPass pass(std::nullopt);
    const glm::mat4 mvp = cameraMatrix(CameraPose{}, kW, kH);
    clear(kW, kH, kGrey);
    const std::vector<std::vector<WindowPoint>> windows = pass.draw3D(oneRing(), mvp, kW, kH);
    ASSERT_EQ(windows.size(), 1u);
    ASSERT_EQ(windows[0].size(), 48u);
    const WindowPoint p = windows[0][12];  // a quarter of the way round
    EXPECT_TRUE(near(readBack().at(static_cast<int>(p.x), static_cast<int>(p.y)), test::toRgb8(kPickColors[0]), 2));
}

TEST_F(RingPassTest, AHiddenRingStillShowsFaintly) {
    RingPass pass(std::nullopt);
    const glm::mat4 mvp = cameraMatrix(CameraPose{}, kW, kH);
    clear(kW, kH, kGrey);
    // Something nearer than the ring everywhere: the depth buffer at the near plane.
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    const std::vector<std::vector<WindowPoint>> windows = pass.draw3D(oneRing(), mvp, kW, kH);
    // Mid-segment: the ribbons of two segments overlap at their joint, blending twice there.
    const WindowPoint p{(windows[0][12].x + windows[0][13].x) / 2, (windows[0][12].y + windows[0][13].y) / 2};
    const Rgba medal = kPickColors[0];
    const Rgb8 faint{static_cast<int>(std::lround(128 * 0.7f + medal.r * 255 * 0.3f)),
                     static_cast<int>(std::lround(128 * 0.7f + medal.g * 255 * 0.3f)),
                     static_cast<int>(std::lround(128 * 0.7f + medal.b * 255 * 0.3f))};
    EXPECT_TRUE(near(readBack().at(static_cast<int>(p.x), static_cast<int>(p.y)), faint, 2));
}

}  // namespace
}  // namespace landsite
