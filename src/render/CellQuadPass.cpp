#include "CellQuadPass.h"

#include <algorithm>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace landsite {

CellQuadPass::CellQuadPass(const std::optional<std::filesystem::path>& shader_dir)
    : image_program_(loadProgram("cell.vert", "cell2d.frag", shader_dir)),
      plane_program_(loadProgram("cell.vert", "plane.frag", shader_dir)),
      id_program_(loadProgram("cell.vert", "id.frag", shader_dir)),
      stream_(sizeof(QuadVertex)) {
    stream_.floats(0, 3, offsetof(QuadVertex, position))
        .floats(1, 2, offsetof(QuadVertex, uv))
        .floats(2, 2, offsetof(QuadVertex, local))
        .floats(3, 4, offsetof(QuadVertex, color))
        .floats(4, 1, offsetof(QuadVertex, strength))
        .unsignedInt(5, offsetof(QuadVertex, id))
        .floats(6, 1, offsetof(QuadVertex, frame));
}

void CellQuadPass::drawImage(const ViewModel& model, const ViewState& view, const ImagePlacement& image,
                             const SceneBuffers& scene, const glm::mat4& mvp, PassOutput output) {
    buildImageQuads(quads_, model, view, image);
    // Kept for drawSelectionFrames: the overlay's planes are built into quads_ before it.
    frames_.clear();
    for (const QuadVertex& v : quads_)
        if (v.frame > 0) frames_.push_back(v);
    if (output == PassOutput::CellIds) {
        drawQuads(id_program_, mvp, scene, quads_);
        return;
    }
    image_program_.use();
    glUniform1f(image_program_.uniform("u_full_tint"), kFullTint);
    glUniform1f(image_program_.uniform("u_shade_contrast"), kShadeContrast);
    glUniform1f(image_program_.uniform("u_shade_lod"), kShadeLod);
    glUniform3f(image_program_.uniform("u_selected"), kSelectedColor.r, kSelectedColor.g, kSelectedColor.b);
    glUniform1i(image_program_.uniform("u_frames_only"), 0);
    crisp_ = std::min(image.sx, image.sy) >= kCrispTexelPx;
    drawQuads(image_program_, mvp, scene, quads_, crisp_ ? GL_NEAREST : GL_LINEAR);
}

void CellQuadPass::drawSelectionFrames(const SceneBuffers& scene, const glm::mat4& mvp) {
    if (frames_.empty()) return;
    image_program_.use();
    glUniform1i(image_program_.uniform("u_frames_only"), 1);
    drawQuads(image_program_, mvp, scene, frames_, crisp_ ? GL_NEAREST : GL_LINEAR);
    glUniform1i(image_program_.uniform("u_frames_only"), 0);
}

// Planes are pulled a hair towards the eye so that they cover the points they were fitted to
// (Figure 39 overlays the planes on the cloud); points standing off a plane still show.
void CellQuadPass::drawPlanes(const ViewModel& model, std::span<const CellResult> cells,
                              std::span<const PlanePatch> patches, std::span<const int> which, bool show_selection,
                              const CameraPose& pose, const SceneBuffers& scene, const glm::mat4& mvp,
                              PassOutput output) {
    buildPlaneQuads(quads_, model, cells, patches, which, show_selection, pose);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    drawQuads(output == PassOutput::CellIds ? id_program_ : plane_program_, mvp, scene, quads_);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

void CellQuadPass::drawQuads(const ShaderProgram& program, const glm::mat4& mvp, const SceneBuffers& scene,
                             std::span<const QuadVertex> quads, GLint magnification) {
    if (quads.empty()) return;
    program.use();
    glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform1i(program.uniform("u_image"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene.texture());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magnification);
    stream_.drawTriangles(quads);
}

}  // namespace landsite
