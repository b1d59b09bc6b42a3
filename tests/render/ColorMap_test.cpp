#include "landsite/render/ColorMap.h"

#include <cmath>

#include <gtest/gtest.h>

namespace landsite {
namespace {

float luminance(const Rgba& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

TEST(ColorMap, ViridisEndsAreMatplotlibsEndColours) {
    // #440154 and #fde725, the published ends of viridis.
    const Rgba lo = viridis(0.0), hi = viridis(1.0);
    EXPECT_NEAR(lo.r * 255, 0x44, 0.01);
    EXPECT_NEAR(lo.g * 255, 0x01, 0.01);
    EXPECT_NEAR(lo.b * 255, 0x54, 0.01);
    EXPECT_NEAR(hi.r * 255, 0xfd, 0.01);
    EXPECT_NEAR(hi.g * 255, 0xe7, 0.01);
    EXPECT_NEAR(hi.b * 255, 0x25, 0.01);
    // The middle of the map is its teal, #21918c (entry 128).
    const Rgba mid = viridis(128 / 255.0);
    EXPECT_NEAR(mid.r * 255, 0x21, 1e-4);
    EXPECT_NEAR(mid.g * 255, 0x91, 1e-4);
    EXPECT_NEAR(mid.b * 255, 0x8c, 1e-4);
}

TEST(ColorMap, ViridisClampsAndRejectsNaN) {
    EXPECT_EQ(viridis(-3.0), viridis(0.0));
    EXPECT_EQ(viridis(7.0), viridis(1.0));
    EXPECT_EQ(viridis(std::nan("")), viridis(0.0));
}

TEST(ColorMap, ViridisLightnessRisesMonotonically) {
    // What makes it readable in grey and to colour-blind eyes: lightness alone orders the values.
    float previous = -1.0f;
    for (int k = 0; k <= 100; ++k) {
        const float l = luminance(viridis(k / 100.0));
        EXPECT_GT(l, previous) << "at t = " << k / 100.0;
        previous = l;
    }
}

TEST(ColorMap, ViridisInterpolatesBetweenEntries) {
    const Rgba a = viridis(10 / 255.0), b = viridis(11 / 255.0);  // entries 10 and 11
    EXPECT_NE(a.g, b.g);
    const Rgba half = viridis((10.5) / 255.0);
    EXPECT_NEAR(half.g, (a.g + b.g) / 2.0, 1e-6);
}

TEST(ColorMap, VerdictColoursAreDistinctInLightnessAndHue) {
    EXPECT_GT(kSafeColor.g, kSafeColor.r);
    EXPECT_GT(kUnsafeColor.r, kUnsafeColor.g);
    EXPECT_GT(kSelectedColor.b, std::max(kSelectedColor.r, kSelectedColor.g));
    // Green and red differ in lightness as well as hue, for red-green colour blindness.
    EXPECT_GT(std::fabs(luminance(kSafeColor) - luminance(kUnsafeColor)), 0.15f);
}

}  // namespace
}  // namespace landsite
