#pragma once
// What is drawn flat in window pixels over the views: textured rectangles (the colour bar, the rank
// labels beside the rings) and the boxes the colour bar keeps off. GL-free; WindowTexturePass
// draws the rectangles. Private to the renderer.
#include <span>
#include <vector>

#include "ViewTransforms.h"
#include "landsite/render/ColorBarImage.h"
#include "landsite/render/RankLabel.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

// One corner of a textured rectangle in window pixels; see shaders/ui.vert.
struct UiVertex {
    float position[2];
    float uv[2];
};

// A w x h rectangle with its top-left corner at window pixel (x, y), showing the texture's
// columns u0..u1.
void appendWindowRect(std::vector<UiVertex>& out, float x, float y, float w, float h, float u0, float u1);

// The box around window points, `margin` more each side.
WindowRect boundsOf(std::span<const WindowPoint> points, float margin);

// The rank labels of the rings seen at `ring_windows` (RingLoops::windows), each label_width x
// label_height at whole pixels beside its ring (placeRankLabel), showing rank k's column of a
// texture holding the labels of ranks 1..kTopPickCount side by side (rankLabelAtlas).
std::vector<UiVertex> rankLabelRects(const ViewModel& model, std::span<const std::vector<WindowPoint>> ring_windows,
                                     int label_width, int label_height, int width, int height);

// What the colour bar keeps off, being what the operator must see: the rings seen at
// `ring_windows` with `ring_margin` around them for their labels and, in 2D (`image` given), the
// selected and picked cells.
std::vector<WindowRect> colorBarAvoidRects(const ViewModel& model, const ViewState& view,
                                           std::span<const std::vector<WindowPoint>> ring_windows, float ring_margin,
                                           const ImagePlacement* image);

}  // namespace landsite
