#include "landsite/render/ColorBarImage.h"

#include <cmath>

#include <gtest/gtest.h>

namespace landsite {
namespace {

void expectPixel(const RgbaImage& image, int x, int y, const std::uint8_t rgb[3]) {
    const std::uint8_t* p = image.at(x, y);
    EXPECT_EQ(p[0], rgb[0]) << "at " << x << "," << y;
    EXPECT_EQ(p[1], rgb[1]) << "at " << x << "," << y;
    EXPECT_EQ(p[2], rgb[2]) << "at " << x << "," << y;
    EXPECT_EQ(p[3], 255);
}

ColorBar slopeBar() {
    AnalysisOptions options;
    options.max_slope_deg = 25.0;
    ColorBar bar;
    bar.title = "SLOPE (DEG)";
    bar.scale = colorScale(ColorMode::Slope, options);
    return bar;
}

TEST(ColorBarImage, GradientEndsAreTheMapsEndColours) {
    for (int scale : {1, 2}) {
        const ColorBarImage bar = drawColorBar(slopeBar(), scale);
        ASSERT_GT(bar.bar_y1, bar.bar_y0);
        ASSERT_GT(bar.bar_x1, bar.bar_x0);
        // The map's ends, its entries 255 and 0, in 8 bits.
        const auto bits = [](const Rgba& c, std::uint8_t out[3]) {
            out[0] = static_cast<std::uint8_t>(std::lround(c.r * 255));
            out[1] = static_cast<std::uint8_t>(std::lround(c.g * 255));
            out[2] = static_cast<std::uint8_t>(std::lround(c.b * 255));
        };
        std::uint8_t top[3], bottom[3];
        bits(viridis(1.0), top);
        bits(viridis(0.0), bottom);
        const int x = (bar.bar_x0 + bar.bar_x1) / 2;
        expectPixel(bar.image, x, bar.bar_y0, top);
        expectPixel(bar.image, x, bar.bar_y1 - 1, bottom);
        EXPECT_EQ(bar.bar_y1 - bar.bar_y0, 100 * scale - 2 * scale);
    }
}

TEST(ColorBarImage, ThresholdTickSitsAtTheLimit) {
    const ColorBarImage bar = drawColorBar(slopeBar(), 1);
    // 25 on 0 .. 50: half way down the gradient.
    const int expected = bar.bar_y0 + static_cast<int>(std::lround(0.5 * (bar.bar_y1 - bar.bar_y0 - 1)));
    EXPECT_EQ(bar.threshold_y, expected);
    const std::uint8_t* tick = bar.image.at((bar.bar_x0 + bar.bar_x1) / 2, bar.threshold_y);
    EXPECT_EQ(tick[0], 255);
    EXPECT_EQ(tick[1], 255);
    EXPECT_EQ(tick[2], 255);
}

TEST(ColorBarImage, DiscreteBarShowsItsSwatches) {
    ColorBar bar;
    bar.title = "VERDICT";
    bar.swatches = {{"SAFE", kSafeColor}, {"UNSAFE", kUnsafeColor}};
    const ColorBarImage img = drawColorBar(bar, 1);
    EXPECT_EQ(img.threshold_y, -1);
    EXPECT_EQ(img.bar_y1, img.bar_y0);
    // Count pixels of the unsafe colour, Okabe and Ito's vermilion: a swatch's inside is 8 x 5 of them.
    int unsafe = 0;
    for (int y = 0; y < img.image.height; ++y)
        for (int x = 0; x < img.image.width; ++x) {
            const std::uint8_t* p = img.image.at(x, y);
            unsafe += p[0] == 213 && p[1] == 94 && p[2] == 0;
        }
    EXPECT_EQ(unsafe, 8 * 5);
}

TEST(ColorBarImage, PanelIsTranslucentAndTextIsOpaque) {
    const ColorBarImage bar = drawColorBar(slopeBar(), 1);
    EXPECT_LT(bar.image.at(0, 0)[3], 255);
    EXPECT_GT(bar.image.at(0, 0)[3], 0);
    int opaque_white = 0;  // the title's strokes
    for (int x = 0; x < bar.image.width; ++x)
        for (int y = 0; y < 14; ++y) {
            const std::uint8_t* p = bar.image.at(x, y);
            opaque_white += p[3] == 255 && p[0] > 200 && p[1] > 200 && p[2] > 200;
        }
    EXPECT_GT(opaque_white, 20);
}

TEST(ColorBarImage, PlacementIsTopRightAndHiddenWhenItDoesNotFit) {
    const ColorBarImage bar = drawColorBar(slopeBar(), 1);
    const ColorBarPlacement place = placeColorBar(bar, 640, 480);
    EXPECT_TRUE(place.visible);
    EXPECT_EQ(place.x + bar.image.width + kColorBarMargin, 640);
    EXPECT_EQ(place.y, kColorBarMargin);
    EXPECT_FALSE(placeColorBar(bar, 40, 480).visible);
    EXPECT_FALSE(placeColorBar(bar, 640, 60).visible);
    EXPECT_EQ(colorBarScale(640, 480), 1);
    EXPECT_EQ(colorBarScale(1280, 960), 2);
}

TEST(ColorBarImage, PlacementKeepsOffWhatMustBeSeen) {
    const ColorBarImage bar = drawColorBar(slopeBar(), 1);
    const int w = 640, h = 480;
    const ColorBarPlacement top_right = placeColorBar(bar, w, h);
    // A top pick under the top-right corner sends the bar to the bottom right.
    const WindowRect pick[1] = {{600, 20, 620, 36}};
    ColorBarPlacement place = placeColorBar(bar, w, h, pick);
    EXPECT_EQ(place.x, top_right.x);
    EXPECT_EQ(place.y, h - kColorBarMargin - bar.image.height);
    // Both right corners taken: the top left.
    const WindowRect right_column[2] = {{600, 20, 620, 36}, {600, 440, 620, 460}};
    place = placeColorBar(bar, w, h, right_column);
    EXPECT_EQ(place.x, kColorBarMargin);
    EXPECT_EQ(place.y, kColorBarMargin);
    // Every corner covered: the least covered wins, the first of equals (a full-screen rectangle
    // covers each corner alike; a second one adds to the top left and the top right).
    const WindowRect everywhere[2] = {{0, 0, 640, 480}, {0, 0, 640, 30}};
    place = placeColorBar(bar, w, h, everywhere);
    EXPECT_TRUE(place.visible);
    EXPECT_EQ(place.x, top_right.x);
    EXPECT_EQ(place.y, h - kColorBarMargin - bar.image.height);
}

TEST(ColorBarImage, FormatTickKeepsAtMostOneDecimal) {
    EXPECT_EQ(formatTick(25.0), "25");
    EXPECT_EQ(formatTick(2.5), "2.5");
    EXPECT_EQ(formatTick(-1.25), "-1.3");
    EXPECT_EQ(formatTick(-0.01), "0");
    EXPECT_EQ(formatTick(90.0), "90");
}

}  // namespace
}  // namespace landsite
