#pragma once
// The nearest miss's blocking map cells (ViewModel::marks) as flat coloured triangles: in window
// pixels for the 2D view, in metres (camera frame) for the 3D one. GL-free; MarkPass draws them.
// Private to the renderer.
#include <vector>

#include "ViewTransforms.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

struct MarkVertex {
    float position[3];
    float color[4];
};

// How much of a mark's colour covers what is under it: the photo and the cloud stay readable
// beneath, the reason's colour still reads as itself.
inline constexpr float kMarkAlpha = 0.85f;

// Two triangles a mark, into `out` (cleared first). 2D: the marks' pixels on the image as it is
// shown (pixel (i, j)'s centre at window (x + (j + 0.5) sx, y + (i + 0.5) sy)); marks without
// pixels are left out.
void buildMarks2D(std::vector<MarkVertex>& out, const ViewModel& model, const ImagePlacement& image);
// 3D: the marks' corners as they are.
void buildMarks3D(std::vector<MarkVertex>& out, const ViewModel& model);

}  // namespace landsite
