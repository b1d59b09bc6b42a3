#pragma once
// The rank numbers beside the top picks' rings: a digit of the bitmap font in the pick's medal
// colour on a dark panel, drawn on the CPU like the colour bar, and where it goes by its ring.
#include <optional>
#include <span>

#include "landsite/render/BitmapFont.h"

namespace landsite {

struct WindowPoint {
    float x = 0, y = 0;  // window pixels, origin top left
};

// The label of rank 1..9 (another number draws the font's hollow box): a panel of 9 x 11 font
// pixels, each a scale x scale block, the digit centred on it.
RgbaImage drawRankLabel(int rank, const Rgba& color, int scale);

// The labels of ranks 1..kTopPickCount in their medal colours (kPickColors) side by side in one
// image, each drawRankLabel's size: what the renderer keeps as one texture.
RgbaImage rankLabelAtlas(int scale);

// The labels' scale for a viewport: twice the colour bar's, so a digit reads at a glance.
int rankLabelScale(int width, int height);

// The top-left corner of a label_w x label_h label for a ring seen at `ring`: its bottom-left
// corner a few pixels up and right of the ring's upper-right-most point (the largest x - y), so
// it sits outside the ring, then moved inside the width x height viewport. Nothing when no point
// of the ring is in the viewport: a label for a ring out of sight would point at nothing.
std::optional<WindowPoint> placeRankLabel(std::span<const WindowPoint> ring, int label_w, int label_h, int width,
                                          int height);

}  // namespace landsite
