#include "landsite/render/ColorMap.h"

#include <cmath>
#include <iterator>
#include <utility>

#include <gtest/gtest.h>

#include "common/ColorDistance.h"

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

// What the operator tells apart in one view must stay apart with each full dichromacy as well as
// with normal vision: at least 25 Delta E (CIE76; ten just-noticeable differences) between any two
// colours of the threshold view, the selection included. The thesis's green and red were 19 apart
// to a deuteranope; Okabe and Ito's blue and vermilion are 90 or more apart to every eye.
TEST(ColorMap, VerdictColoursStayApartWithEveryColourVision) {
    const std::pair<const char*, Rgba> shown[] = {
        {"safe", kSafeColor}, {"unsafe", kUnsafeColor}, {"unknown", kUnknownColor}, {"selected", kSelectedColor}};
    for (test::Vision v : test::kVisions)
        for (std::size_t a = 0; a < std::size(shown); ++a)
            for (std::size_t b = a + 1; b < std::size(shown); ++b)
                EXPECT_GE(test::deltaE76(test::seenWith(v, test::srgbOf(shown[a].second)),
                                         test::seenWith(v, test::srgbOf(shown[b].second))),
                          25.0)
                    << shown[a].first << " and " << shown[b].first << " with " << test::toString(v);
    // Safe and unsafe most of all: 80 apart for every eye.
    for (test::Vision v : test::kVisions)
        EXPECT_GE(test::deltaE76(test::seenWith(v, test::srgbOf(kSafeColor)),
                                 test::seenWith(v, test::srgbOf(kUnsafeColor))),
                  80.0)
            << test::toString(v);
}

// The same for the top-picks view (the three picks, the rest dimmed, the selection), at 20 Delta E:
// the sky blue and reddish purple are Okabe and Ito's closest pair for a protanope (about 21).
TEST(ColorMap, TopPickColoursStayApartWithEveryColourVision) {
    const std::pair<const char*, Rgba> shown[] = {{"1st", kPickColors[0]},
                                                  {"2nd", kPickColors[1]},
                                                  {"3rd", kPickColors[2]},
                                                  {"other", kDimmedColor},
                                                  {"selected", kSelectedColor}};
    for (test::Vision v : test::kVisions)
        for (std::size_t a = 0; a < std::size(shown); ++a)
            for (std::size_t b = a + 1; b < std::size(shown); ++b)
                EXPECT_GE(test::deltaE76(test::seenWith(v, test::srgbOf(shown[a].second)),
                                         test::seenWith(v, test::srgbOf(shown[b].second))),
                          20.0)
                    << shown[a].first << " and " << shown[b].first << " with " << test::toString(v);
}

TEST(ColorMap, DeltaE76OfBlackAndWhiteIsTheirLightnessApart) {
    EXPECT_NEAR(test::deltaE76({0, 0, 0}, {1, 1, 1}), 100.0, 0.01);
    EXPECT_NEAR(test::deltaE76({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}), 0.0, 1e-12);
}

}  // namespace
}  // namespace landsite
