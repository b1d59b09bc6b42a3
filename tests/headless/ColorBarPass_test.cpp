// The colour bar drawn alone: its gradient's ends in the map's end colours, in the corner that
// placeColorBar picks clear of what it must keep off.
#include "ColorBarPass.h"

#include "PixelTest.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

using test::kGrey;
constexpr int kW = 320, kH = 240;

ColorBar slopeBar() {
    ColorBar bar;
    bar.title = "SLOPE (DEG)";
    bar.scale = ColorScale{"SLOPE", "DEG", 0.0, 40.0, 20.0};
    return bar;
}

// Entry k of the map in 8 bits (viridis at k / 255 is the entry itself).
Rgb8 viridisByte(int k) {
    const Rgba c = viridis(k / 255.0);
    auto bits = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255)); };
    return {bits(c.r), bits(c.g), bits(c.b)};
}

class ColorBarPassTest : public test::PassTest {
protected:
    // Draws the slope bar keeping off `avoid`; checks the gradient's ends where placeColorBar says.
    void expectBarWhereItIsPlaced(std::span<const WindowRect> avoid) {
        ColorBarPass pass;
        const WindowTexturePass window(std::nullopt);
        clear(kW, kH, kGrey);
        pass.draw(slopeBar(), kW, kH, avoid, window);
        const test::Picture pic = readBack();
        const ColorBarImage bar = drawColorBar(slopeBar(), colorBarScale(kW, kH));
        const ColorBarPlacement place = placeColorBar(bar, kW, kH, avoid);
        ASSERT_TRUE(place.visible);
        const int x = place.x + (bar.bar_x0 + bar.bar_x1) / 2;
        EXPECT_TRUE(near(pic.at(x, place.y + bar.bar_y0), viridisByte(255), 1));
        EXPECT_TRUE(near(pic.at(x, place.y + bar.bar_y1 - 1), viridisByte(0), 1));
        EXPECT_TRUE(near(pic.at(x, place.y + bar.threshold_y), {255, 255, 255}, 1));  // the limit's tick
    }
};

TEST_F(ColorBarPassTest, TheBarsGradientRunsFromTheMapsTopColourToItsBottomOne) {
    expectBarWhereItIsPlaced({});
    // The top-right corner it took is the bar's; the opposite one is untouched.
    const test::Picture pic = readBack();
    EXPECT_FALSE(near(pic.at(kW - kColorBarMargin - 2, kColorBarMargin + 2), kGrey, 10));
    EXPECT_TRUE(near(pic.at(kColorBarMargin + 2, kH - kColorBarMargin - 2), kGrey, 0));
}

TEST_F(ColorBarPassTest, TheBarKeepsOffWhatItIsToldToAvoid) {
    const std::vector<WindowRect> top_right = {{kW / 2.0f, 0.0f, static_cast<float>(kW), kH / 2.0f}};
    expectBarWhereItIsPlaced(top_right);
    EXPECT_TRUE(near(readBack().at(kW - kColorBarMargin - 2, kColorBarMargin + 2), kGrey, 0));
}

TEST_F(ColorBarPassTest, AWindowTooSmallForTheBarShowsNone) {
    ColorBarPass pass;
    const WindowTexturePass window(std::nullopt);
    clear(20, 20, kGrey);
    pass.draw(slopeBar(), 20, 20, {}, window);
    const test::Picture pic = readBack();
    for (int y = 0; y < 20; y += 3)
        for (int x = 0; x < 20; x += 3) EXPECT_TRUE(near(pic.at(x, y), kGrey, 0)) << x << "," << y;
}

TEST(ColorBarKey, ChangesWithTheTitleTheScaleAndTheThreshold) {
    const ColorBar bar = slopeBar();
    const std::string key = colorBarKey(bar, 1);
    EXPECT_EQ(key, colorBarKey(slopeBar(), 1));
    EXPECT_NE(key, colorBarKey(bar, 2));
    ColorBar other = bar;
    other.title = "NEIGHBOR (DEG)";
    EXPECT_NE(key, colorBarKey(other, 1));
    other = bar;
    other.scale->max = 60.0;
    EXPECT_NE(key, colorBarKey(other, 1));
    other = bar;
    other.scale->threshold.reset();
    EXPECT_NE(key, colorBarKey(other, 1));
}

}  // namespace
}  // namespace landsite
