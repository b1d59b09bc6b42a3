#pragma once
// The cells drawn as quads: each cell's patch of the image with its tint (the 2D view) and the
// cells' planes (3D), in colour or as cell ids (QuadGeometry builds the vertices). Private to the
// renderer; needs the GL context it was made in.
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "PassOutput.h"
#include "QuadGeometry.h"
#include "SceneBuffers.h"
#include "ShaderProgram.h"
#include "VertexStream.h"

namespace landsite {

// How shaders/cell2d.frag tints the image (its comment says why): from kFullTint (the default
// ViewState::tint_opacity) up a cell shows its swatch's colour lit by the photo's shading, the
// photo's luminance relative to its mip level kShadeLod (8 x 8 texel means, finer than any cell of
// the usual grids) raised to kShadeContrast, which keeps the ground's texture readable while its
// darkest and lightest texels stay near the swatch.
inline constexpr float kFullTint = 0.45f;
inline constexpr float kShadeContrast = 0.5f;
inline constexpr float kShadeLod = 3.0f;
// From this many window pixels a texel the 2D image is magnified without filtering: an operator
// zooms in to see the camera's pixels, and bilinear filtering would blur them into a soft blob.
// Below it (the image fitted to the view, a little larger than itself) filtering keeps it smooth.
inline constexpr float kCrispTexelPx = 3.0f;

class CellQuadPass {
public:
    // Compiles shaders/cell.vert with cell2d.frag, plane.frag and id.frag.
    explicit CellQuadPass(const std::optional<std::filesystem::path>& shader_dir);

    // The 2D view's image and tinted cells (buildImageQuads), the selected ones framed; `mvp` maps
    // window pixels to clip space.
    void drawImage(const ViewModel& model, const ViewState& view, const ImagePlacement& image,
                   const SceneBuffers& scene, const glm::mat4& mvp, PassOutput output);
    // The selected cells' frames of the last drawImage again, over what was drawn since (the 2D
    // overlay's points and planes would hide them); `mvp` maps window pixels to clip space.
    void drawSelectionFrames(const SceneBuffers& scene, const glm::mat4& mvp);
    // The planes of the cells `which` over their patches (buildPlaneQuads), seen from `pose`
    // through `mvp`.
    void drawPlanes(const ViewModel& model, std::span<const CellResult> cells, std::span<const PlanePatch> patches,
                    std::span<const int> which, bool show_selection, const CameraPose& pose,
                    const SceneBuffers& scene, const glm::mat4& mvp, PassOutput output);

private:
    void drawQuads(const ShaderProgram& program, const glm::mat4& mvp, const SceneBuffers& scene,
                   std::span<const QuadVertex> quads, GLint magnification = GL_LINEAR);

    ShaderProgram image_program_, plane_program_, id_program_;
    VertexStream stream_;
    std::vector<QuadVertex> quads_;   // scratch, rebuilt each frame
    std::vector<QuadVertex> frames_;  // the selected cells' of the last drawImage
    bool crisp_ = false;              // the last drawImage magnified without filtering
};

}  // namespace landsite
