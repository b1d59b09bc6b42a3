// The rank labels drawn alone: a pick's digit in its medal colour on a dark panel beside its ring.
#include "RankLabelPass.h"

#include <cmath>

#include "PixelTest.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

using test::kGrey;
constexpr int kW = 320, kH = 240;

// A ring of rank `rank` seen as a square of side 60 about window (100, 120).
ViewModel ringOfRank(int rank, std::vector<std::vector<WindowPoint>>& windows) {
    PickRing ring;
    ring.rank = rank;
    ring.color = kPickColors[rank - 1];
    ViewModel model;
    model.rings = {ring};
    windows = {{{70, 90}, {130, 90}, {130, 150}, {70, 150}}};
    return model;
}

class RankLabelPassTest : public test::PassTest {};

TEST_F(RankLabelPassTest, ARingsRankIsItsDigitInItsMedalColourOnADarkPanel) {
    RankLabelPass pass;
    const WindowTexturePass window(std::nullopt);
    std::vector<std::vector<WindowPoint>> windows;
    const ViewModel model = ringOfRank(2, windows);
    clear(kW, kH, kGrey);
    pass.draw(model, windows, kW, kH, window);
    const test::Picture pic = readBack();
    const RgbaImage label = drawRankLabel(2, kPickColors[1], rankLabelScale(kW, kH));
    EXPECT_EQ(pass.labelWidth(), label.width);
    EXPECT_EQ(pass.labelHeight(), label.height);
    const WindowPoint at = placeRankLabel(windows[0], label.width, label.height, kW, kH).value();
    const int lx = static_cast<int>(std::lround(at.x)), ly = static_cast<int>(std::lround(at.y));
    // Texel for texel the label, blended over the grey by its alpha.
    int same = 0;
    for (int y = 0; y < label.height; ++y)
        for (int x = 0; x < label.width; ++x) {
            const std::uint8_t* t = label.at(x, y);
            const float a = t[3] / 255.0f;
            auto over = [&](int v) { return static_cast<int>(std::lround(v * a + 128 * (1 - a))); };
            same += near(pic.at(lx + x, ly + y), {over(t[0]), over(t[1]), over(t[2])}, 2);
        }
    EXPECT_EQ(same, label.width * label.height);
    int digit = 0;
    for (int y = ly; y < ly + label.height; ++y)
        for (int x = lx; x < lx + label.width; ++x) digit += near(pic.at(x, y), test::toRgb8(kPickColors[1]), 2);
    EXPECT_GT(digit, 20) << "no '2' in the medal colour at " << lx << "," << ly;
}

TEST_F(RankLabelPassTest, NoRingsNoLabels) {
    RankLabelPass pass;
    const WindowTexturePass window(std::nullopt);
    clear(kW, kH, kGrey);
    pass.draw(ViewModel{}, {}, kW, kH, window);
    EXPECT_EQ(pass.labelWidth(), 0);
    const test::Picture pic = readBack();
    for (int y = 0; y < kH; y += 7)
        for (int x = 0; x < kW; x += 7) ASSERT_TRUE(near(pic.at(x, y), kGrey, 0)) << x << "," << y;
}

}  // namespace
}  // namespace landsite
