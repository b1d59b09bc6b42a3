#pragma once
// A tiny 5 x 7 pixel font (digits, capitals and the few signs the legend needs) so that the colour
// bar carries its numbers in an offscreen render, where there is no ImGui. Drawn on the CPU into
// an RGBA image that the renderer shows as a texture.
#include <cstdint>
#include <string_view>
#include <vector>

#include "landsite/render/ColorMap.h"

namespace landsite {

struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // row-major, top row first, 4 bytes a pixel

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
    std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    void fill(int x0, int y0, int x1, int y1, const Rgba& color);  // [x0, x1) x [y0, y1), clipped
};

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// The 7 rows of a glyph, bit 4 the leftmost column; lower case is drawn as upper case and a
// character the font lacks as a hollow box. '~' is the degree sign.
const std::uint8_t* glyphRows(char c);
int textWidth(std::string_view text, int scale);
// Draws text with its top-left corner at (x, y), each font pixel a scale x scale block, clipped.
void drawText(RgbaImage& image, int x, int y, std::string_view text, const Rgba& color, int scale);

}  // namespace landsite
