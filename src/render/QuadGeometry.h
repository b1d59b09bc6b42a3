#pragma once
// The cells' quads as vertices: each cell's patch of the image with its tint (the 2D view) and
// the cells' planes (3D). GL-free; CellQuadPass uploads and draws them. Private to the renderer.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "PlanePatch.h"
#include "ViewTransforms.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

// One vertex of a cell quad (2D) or plane (3D); see shaders/cell.vert.
struct QuadVertex {
    float position[3];
    float uv[2];
    float local[2];
    float color[4];
    float strength;
    float frame;  // 2D: the selection's frame, window pixels wide inside the cell's edge (0: none)
    std::uint32_t id;
};

inline constexpr float kSelectedStrength = 0.6f;  // 3D: the selection shows even with the tint turned off
// A selected cell of the 2D view keeps its colour mode's tint, so that the verdict under the
// selection still reads, and is framed in kSelectedColor this many window pixels wide, whatever
// the zoom and even with the tint turned off.
inline constexpr float kSelectionFramePx = 3.0f;

// Appends the two triangles of a quad given its corners in the order (0,0) (1,0) (1,1) (0,1).
void appendQuad(std::vector<QuadVertex>& out, const std::array<glm::vec3, 4>& corner,
                const std::array<glm::vec2, 4>& uv, const Rgba& color, float strength, std::uint32_t id,
                float frame = 0.0f);

// The 2D view, into `out` (cleared first), in window pixels: each cell's patch of the image with
// its tint, over the whole image when the cells leave some of it uncovered.
void buildImageQuads(std::vector<QuadVertex>& out, const ViewModel& model, const ViewState& view,
                     const ImagePlacement& image);

// Planes of the cells `which` (indices into model.cells, `cells` and `patches`) in metres, into
// `out` (cleared first), each over its patch (planePatches); selected ones in kSelectedColor when
// `show_selection`. Each plane is drawn 3 RMS residuals towards the eye of `pose`, so that it
// covers the noise of the points it was fitted to (Figure 39 draws the planes over the cloud)
// instead of being speckled by them, while points that stand off it (an obstacle the fit did not
// explain) still show through.
void buildPlaneQuads(std::vector<QuadVertex>& out, const ViewModel& model, std::span<const CellResult> cells,
                     std::span<const PlanePatch> patches, std::span<const int> which, bool show_selection,
                     const CameraPose& pose);

}  // namespace landsite
