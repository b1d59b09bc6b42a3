#pragma once
// The colour bar drawn on the CPU: a dark translucent panel with the title, then either a vertical
// gradient (top = scale max) with labelled ends and a tick at the threshold, or a list of swatches.
#include <span>
#include <string>

#include "landsite/render/BitmapFont.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

struct ColorBarImage {
    RgbaImage image;
    // The gradient's rectangle inside the image, [x0, x1) x [y0, y1): row y0 shows the scale's
    // max (viridis(1)), row y1 - 1 its min (viridis(0)). Empty for discrete bars.
    int bar_x0 = 0, bar_x1 = 0, bar_y0 = 0, bar_y1 = 0;
    int threshold_y = -1;  // the tick's row, or -1
};

// Draws the bar with each font pixel a scale x scale block (the gradient is 100 * scale rows).
ColorBarImage drawColorBar(const ColorBar& bar, int scale);

// The scale the renderer uses for a viewport: 2 from 700 rows up, else 1.
int colorBarScale(int width, int height);

// Where the renderer puts a drawn bar: its top-left corner in window pixels (origin top left),
// kColorBarMargin in from a corner of the viewport. The corner is the first of top right, bottom
// right, top left and bottom left whose panel overlaps none of `avoid` (what the operator must
// see: selected cells, the top picks), else the one overlapping them least. visible is false
// when the viewport cannot hold the bar.
inline constexpr int kColorBarMargin = 8;
struct WindowRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window pixels, [x0, x1) x [y0, y1)
};
struct ColorBarPlacement {
    int x = 0, y = 0;
    bool visible = false;
};
ColorBarPlacement placeColorBar(const ColorBarImage& bar, int width, int height,
                                std::span<const WindowRect> avoid = {});

// Text for a figure on the bar: "25", "2.5", "-1.5" (at most one decimal, no trailing zero).
std::string formatTick(double value);

}  // namespace landsite
