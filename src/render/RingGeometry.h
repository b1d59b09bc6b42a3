#pragma once
// The top picks' rings as vertices: each ring a closed loop drawn as a ribbon of constant width in
// window pixels (shaders/ring.vert), and the same loop in window pixels for what must keep off it
// or sit beside it (the colour bar, the rank labels). GL-free; RingPass draws them. Private to the
// renderer.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "ViewTransforms.h"
#include "landsite/render/ColorMap.h"
#include "landsite/render/RankLabel.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

// One corner of a ring's ribbon segment; see shaders/ring.vert.
struct RingVertex {
    float from[3];
    float to[3];
    float corner[2];
    float color[4];
};

// Appends the ribbon of the closed loop `loop` (the last point joins the first): two triangles a
// segment, each corner carrying both ends of its segment.
void appendRibbon(std::vector<RingVertex>& out, std::span<const glm::vec3> loop, const Rgba& color);

// Half the width of a ring's colour band, in pixels: 3 pixels wide up to a 480-row view, wider in
// larger ones.
float ringHalfWidth(int width, int height);

// The half width of a ring's dark outline, drawn under its colour band of half width `half`.
float ringOutlineHalfWidth(float half);

// Each ring of a ViewModel as its pass draws it (`loops`, in the space its matrix expects) and in
// window pixels (`windows`, origin top left).
struct RingLoops {
    std::vector<std::vector<glm::vec3>> loops;
    std::vector<std::vector<WindowPoint>> windows;
};

// The 2D view: the rings' pixels on the image as it is shown (pixel (i, j)'s centre at window
// (x + (j + 0.5) sx, y + (i + 0.5) sy)); the loops are in window pixels too.
RingLoops ringLoops2D(const ViewModel& model, const ImagePlacement& image);

// The 3D view: the rings' points in metres, and where `mvp` puts them in a width x height window
// (a point behind the eye has no window point).
RingLoops ringLoops3D(const ViewModel& model, const glm::mat4& mvp, int width, int height);

// The ribbons of one pass over the rings' loops, into `out` (cleared first): in `outline` when
// given, else each ring's colour at `alpha`.
void buildRingRibbons(std::vector<RingVertex>& out, const ViewModel& model,
                      const std::vector<std::vector<glm::vec3>>& loops, const Rgba* outline, float alpha);

}  // namespace landsite
