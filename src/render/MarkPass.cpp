#include "MarkPass.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace landsite {

MarkPass::MarkPass(const std::optional<std::filesystem::path>& shader_dir)
    : program_(loadProgram("mark.vert", "ring.frag", shader_dir)), stream_(sizeof(MarkVertex)) {
    stream_.floats(0, 3, offsetof(MarkVertex, position)).floats(1, 4, offsetof(MarkVertex, color));
}

void MarkPass::drawVertices(const glm::mat4& mvp) {
    if (vertices_.empty()) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    stream_.drawTriangles(std::span<const MarkVertex>(vertices_));
    glDisable(GL_BLEND);
}

void MarkPass::draw2D(const ViewModel& model, const ImagePlacement& image, int width, int height) {
    if (model.marks.empty()) return;
    buildMarks2D(vertices_, model, image);
    glDisable(GL_DEPTH_TEST);
    drawVertices(windowProjection(width, height));
}

void MarkPass::draw3D(const ViewModel& model, const glm::mat4& mvp) {
    if (model.marks.empty()) return;
    buildMarks3D(vertices_, model);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // blended: what is drawn after still shows through
    drawVertices(mvp);
    glDepthMask(GL_TRUE);
}

}  // namespace landsite
