#include "landsite/render/RankLabel.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

std::uint8_t byteOf(float v) { return static_cast<std::uint8_t>(v * 255.0f + 0.5f); }

TEST(RankLabel, IsTheDigitInTheMedalColourOnADarkPanel) {
    const Rgba colour{0.34f, 0.71f, 0.91f, 1.0f};
    const RgbaImage label = drawRankLabel(2, colour, 3);
    ASSERT_EQ(label.width, 27);  // 9 x 11 font pixels of 3 x 3
    ASSERT_EQ(label.height, 33);
    // The corner is the panel: black at 75%.
    EXPECT_EQ(label.at(0, 0)[0], 0);
    EXPECT_EQ(label.at(0, 0)[3], byteOf(0.75f));
    // As many lit pixels in the colour as the glyph has bits, nine a bit.
    int bits = 0;
    for (int r = 0; r < kGlyphHeight; ++r) bits += std::popcount(static_cast<unsigned>(glyphRows('2')[r]));
    int lit = 0;
    for (int y = 0; y < label.height; ++y)
        for (int x = 0; x < label.width; ++x) {
            const std::uint8_t* p = label.at(x, y);
            if (p[3] == 255) {
                EXPECT_EQ(p[0], byteOf(colour.r));
                EXPECT_EQ(p[1], byteOf(colour.g));
                EXPECT_EQ(p[2], byteOf(colour.b));
                ++lit;
            }
        }
    EXPECT_EQ(lit, 9 * bits);
    // The digit starts two font pixels in: '2' has its top row's middle three lit, so font pixel
    // (3, 2) is the colour and (2, 2) the panel.
    EXPECT_EQ(label.at(3 * 3, 2 * 3)[3], 255);
    EXPECT_EQ(label.at(2 * 3, 2 * 3)[3], byteOf(0.75f));
}

TEST(RankLabel, AnotherNumberIsTheHollowBox) {
    const RgbaImage label = drawRankLabel(12, {1, 1, 1, 1}, 1);
    int lit = 0;
    for (int y = 0; y < label.height; ++y)
        for (int x = 0; x < label.width; ++x) lit += label.at(x, y)[3] == 255;
    EXPECT_EQ(lit, 5 + 5 + 2 * 5);  // the box's top and bottom rows and its two sides
}

std::vector<WindowPoint> circle(float cx, float cy, float r) {
    std::vector<WindowPoint> ring;
    for (int k = 0; k < 48; ++k) {
        const float a = static_cast<float>(2.0 * kPi * k / 48);
        ring.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return ring;
}

TEST(RankLabel, SitsUpAndRightOfTheRingOutsideIt) {
    const std::vector<WindowPoint> ring = circle(100, 100, 50);
    const WindowPoint at = placeRankLabel(ring, 18, 22, 400, 300).value();
    // The upper-right-most point is at 45 degrees (window y grows down): (135.36, 64.64); the
    // label's bottom-left corner 4 px (a fifth of its height) up and right of it.
    EXPECT_NEAR(at.x, 100 + 50 * std::sqrt(0.5f) + 4, 1e-3);
    EXPECT_NEAR(at.y, 100 - 50 * std::sqrt(0.5f) - 4 - 22, 1e-3);
    EXPECT_GT(std::hypot(at.x - 100, at.y + 22 - 100), 50.0f);
}

TEST(RankLabel, StaysInsideTheViewport) {
    const WindowPoint right = placeRankLabel(circle(390, 150, 20), 18, 22, 400, 300).value();
    EXPECT_FLOAT_EQ(right.x, 400 - 18);
    const WindowPoint top = placeRankLabel(circle(100, 5, 20), 18, 22, 400, 300).value();
    EXPECT_FLOAT_EQ(top.y, 0);
    // A ring out of sight has no label, nor has no ring.
    EXPECT_FALSE(placeRankLabel(circle(450, 150, 20), 18, 22, 400, 300).has_value());
    EXPECT_FALSE(placeRankLabel({}, 18, 22, 400, 300).has_value());
    EXPECT_EQ(rankLabelScale(640, 480), 2);
    EXPECT_EQ(rankLabelScale(1400, 860), 4);
}

TEST(RankLabel, TheAtlasHoldsEachRanksLabelInItsMedalColourSideBySide) {
    const RgbaImage atlas = rankLabelAtlas(2);
    const RgbaImage first = drawRankLabel(1, kPickColors[0], 2);
    ASSERT_EQ(atlas.width, kTopPickCount * first.width);
    ASSERT_EQ(atlas.height, first.height);
    for (int k = 0; k < kTopPickCount; ++k) {
        const RgbaImage label = drawRankLabel(k + 1, kPickColors[k], 2);
        int differ = 0;
        for (int y = 0; y < label.height; ++y)
            for (int x = 0; x < label.width; ++x)
                differ += !std::equal(label.at(x, y), label.at(x, y) + 4, atlas.at(k * label.width + x, y));
        EXPECT_EQ(differ, 0) << "rank " << k + 1;
    }
}

}  // namespace
}  // namespace landsite
