#include "RingGeometry.h"

#include <gtest/gtest.h>

namespace landsite {
namespace {

constexpr Rgba kMedal{1.0f, 0.8f, 0.1f, 1.0f};
constexpr Rgba kDark{0.0f, 0.0f, 0.0f, 0.85f};

TEST(RingGeometry, ARibbonHasTwoTrianglesASegmentAndClosesTheLoop) {
    const std::vector<glm::vec3> loop = {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}};
    std::vector<RingVertex> out;
    appendRibbon(out, loop, kMedal);
    ASSERT_EQ(out.size(), 18u);
    // The last segment runs from the last point back to the first.
    EXPECT_FLOAT_EQ(out[12].from[0], 4.0f);
    EXPECT_FLOAT_EQ(out[12].from[1], 3.0f);
    EXPECT_FLOAT_EQ(out[12].to[0], 0.0f);
    EXPECT_FLOAT_EQ(out[12].to[1], 0.0f);
    // Corners: (end, side) of (0,-1) (1,-1) (1,1) (0,-1) (1,1) (0,1).
    const float corner[6][2] = {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}};
    for (int k = 0; k < 6; ++k) {
        EXPECT_FLOAT_EQ(out[6 + k].corner[0], corner[k][0]);
        EXPECT_FLOAT_EQ(out[6 + k].corner[1], corner[k][1]);
        EXPECT_FLOAT_EQ(out[6 + k].from[0], 4.0f);
        EXPECT_FLOAT_EQ(out[6 + k].to[1], 3.0f);
    }
    EXPECT_FLOAT_EQ(out[0].color[1], 0.8f);
    EXPECT_FLOAT_EQ(out[0].color[3], 1.0f);
}

TEST(RingGeometry, ALoopOfOnePointHasNoRibbon) {
    std::vector<RingVertex> out;
    const std::vector<glm::vec3> one = {{1, 2, 3}};
    appendRibbon(out, one, kMedal);
    EXPECT_TRUE(out.empty());
}

TEST(RingGeometry, BandsAreThreePixelsUpTo480RowsAndWiderBeyond) {
    EXPECT_FLOAT_EQ(ringHalfWidth(640, 480), 1.5f);
    EXPECT_FLOAT_EQ(ringHalfWidth(160, 120), 1.5f);
    EXPECT_FLOAT_EQ(ringHalfWidth(1920, 1080), 1080.0f / 320.0f);
    // The outline reaches at least a pixel past the band, 60 % of its half width in larger views.
    EXPECT_FLOAT_EQ(ringOutlineHalfWidth(1.5f), 2.5f);
    EXPECT_FLOAT_EQ(ringOutlineHalfWidth(5.0f), 8.0f);
}

ViewModel oneRing() {
    ViewModel model;
    PickRing ring;
    ring.rank = 1;
    ring.color = kMedal;
    ring.pixels = {Eigen::Vector2d(1, 0), Eigen::Vector2d(3, 1)};
    ring.points = {Eigen::Vector3d(1, 0, 2), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 4)};
    model.rings = {ring};
    return model;
}

TEST(RingGeometry, TwoDRingsRunThroughThePixelCentresAsTheImageIsShown) {
    const RingLoops rings = ringLoops2D(oneRing(), placeImage(4, 2, 8, 8));  // scale 2, 2 rows down
    ASSERT_EQ(rings.loops.size(), 1u);
    ASSERT_EQ(rings.windows.size(), 1u);
    ASSERT_EQ(rings.windows[0].size(), 2u);
    EXPECT_FLOAT_EQ(rings.windows[0][0].x, 3.0f);  // (1 + 0.5) x 2
    EXPECT_FLOAT_EQ(rings.windows[0][0].y, 3.0f);  // 2 + (0 + 0.5) x 2
    EXPECT_FLOAT_EQ(rings.windows[0][1].x, 7.0f);
    EXPECT_FLOAT_EQ(rings.windows[0][1].y, 5.0f);
    ASSERT_EQ(rings.loops[0].size(), 2u);
    EXPECT_FLOAT_EQ(rings.loops[0][1].x, 7.0f);
    EXPECT_FLOAT_EQ(rings.loops[0][1].y, 5.0f);
    EXPECT_FLOAT_EQ(rings.loops[0][1].z, 0.0f);
}

TEST(RingGeometry, ThreeDRingsKeepTheirPointsAndSeeOnlyThoseInFrontInTheWindow) {
    // Clip w = z: a point at z = 2 is in front, one at z = -1 behind the eye.
    glm::mat4 mvp(1.0f);
    mvp[2][3] = 1.0f;
    mvp[3][3] = 0.0f;
    const RingLoops rings = ringLoops3D(oneRing(), mvp, 200, 100);
    ASSERT_EQ(rings.loops[0].size(), 3u);
    EXPECT_FLOAT_EQ(rings.loops[0][1].z, -1.0f);
    ASSERT_EQ(rings.windows[0].size(), 2u);
    EXPECT_FLOAT_EQ(rings.windows[0][0].x, 150.0f);  // x / w = 0.5: three quarters across
    EXPECT_FLOAT_EQ(rings.windows[0][0].y, 50.0f);
    EXPECT_FLOAT_EQ(rings.windows[0][1].x, 100.0f);
    EXPECT_FLOAT_EQ(rings.windows[0][1].y, 50.0f - 0.25f * 50.0f);  // y / w = 0.25, up
}

TEST(RingGeometry, RibbonsTakeTheOutlineOrEachRingsColourAtTheAlphaGiven) {
    const ViewModel model = oneRing();
    const RingLoops rings = ringLoops2D(model, placeImage(4, 2, 4, 2));
    std::vector<RingVertex> out(5);
    buildRingRibbons(out, model, rings.loops, nullptr, 0.3f);
    ASSERT_EQ(out.size(), 12u);
    EXPECT_FLOAT_EQ(out[0].color[0], kMedal.r);
    EXPECT_FLOAT_EQ(out[0].color[3], 0.3f);
    buildRingRibbons(out, model, rings.loops, &kDark, 0.3f);
    ASSERT_EQ(out.size(), 12u);
    EXPECT_FLOAT_EQ(out[11].color[0], 0.0f);
    EXPECT_FLOAT_EQ(out[11].color[3], 0.85f);  // the outline's own alpha
}

}  // namespace
}  // namespace landsite
