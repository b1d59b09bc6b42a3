#include "landsite/render/BitmapFont.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace landsite {
namespace {

int litPixels(const RgbaImage& image) {
    int lit = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) lit += image.at(x, y)[3] != 0;
    return lit;
}

TEST(BitmapFont, EveryLegendCharacterHasItsOwnGlyph) {
    const std::string needed = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.-+()~/:%";
    const std::uint8_t* missing = glyphRows('\x01');
    std::set<std::vector<std::uint8_t>> shapes;
    for (char c : needed) {
        const std::uint8_t* rows = glyphRows(c);
        EXPECT_NE(rows, missing) << "no glyph for '" << c << "'";
        shapes.insert(std::vector<std::uint8_t>(rows, rows + kGlyphHeight));
        for (int r = 0; r < kGlyphHeight; ++r) EXPECT_LT(rows[r], 1u << kGlyphWidth) << c;
    }
    EXPECT_EQ(shapes.size(), needed.size()) << "two characters share a glyph";
    EXPECT_EQ(glyphRows('a'), glyphRows('A'));  // lower case drawn as capitals
}

TEST(BitmapFont, TextWidthCountsAdvancesAndScale) {
    EXPECT_EQ(textWidth("", 1), 0);
    EXPECT_EQ(textWidth("8", 1), kGlyphWidth);
    EXPECT_EQ(textWidth("25", 1), kGlyphAdvance + kGlyphWidth);
    EXPECT_EQ(textWidth("25", 3), 3 * (kGlyphAdvance + kGlyphWidth));
}

TEST(BitmapFont, DrawTextPaintsTheGlyphPixelsScaled) {
    RgbaImage image(20, 20);
    drawText(image, 2, 3, "1", {1, 0, 0, 1}, 2);
    // Each lit pixel of the 5 x 7 glyph becomes a 2 x 2 block.
    int font_pixels = 0;
    const std::uint8_t* rows = glyphRows('1');
    for (int r = 0; r < kGlyphHeight; ++r)
        for (int c = 0; c < kGlyphWidth; ++c) font_pixels += (rows[r] >> (kGlyphWidth - 1 - c)) & 1;
    EXPECT_EQ(litPixels(image), font_pixels * 4);
    // Its top row is "..#..": the stroke at font column 2 lands at x = 2 + 2*2, y = 3.
    EXPECT_EQ(image.at(6, 3)[0], 255);
    EXPECT_EQ(image.at(6, 3)[3], 255);
    EXPECT_EQ(image.at(2, 3)[3], 0);
}

TEST(BitmapFont, DrawingIsClippedToTheImage) {
    RgbaImage image(4, 4);
    drawText(image, -3, -3, "888", {1, 1, 1, 1}, 1);
    drawText(image, 2, 2, "888", {1, 1, 1, 1}, 4);
    EXPECT_GT(litPixels(image), 0);
    EXPECT_LE(litPixels(image), 16);
}

}  // namespace
}  // namespace landsite
