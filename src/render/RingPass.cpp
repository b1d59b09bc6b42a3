#include "RingPass.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace landsite {
namespace {

// The rings' dark edge: it keeps a ring readable on ground of its own colour, and on its cells'
// tint or planes, which are its colour too.
constexpr Rgba kRingOutline{0.0f, 0.0f, 0.0f, 0.85f};
// How much of a ring's colour shows where the cloud hides it in 3D: enough to find it.
constexpr float kHiddenRingAlpha = 0.3f;

void blendOver() {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace

RingPass::RingPass(const std::optional<std::filesystem::path>& shader_dir)
    : program_(loadProgram("ring.vert", "ring.frag", shader_dir)), stream_(sizeof(RingVertex)) {
    stream_.floats(0, 3, offsetof(RingVertex, from))
        .floats(1, 3, offsetof(RingVertex, to))
        .floats(2, 2, offsetof(RingVertex, corner))
        .floats(3, 4, offsetof(RingVertex, color));
}

// One pass over the rings' loops (in the space `mvp` expects): ribbons half_width pixels either
// side of the line, in `outline` when given, else each ring's colour at `alpha`. Blending and the
// depth state are the caller's.
void RingPass::drawRibbons(const ViewModel& model, const std::vector<std::vector<glm::vec3>>& loops,
                           const glm::mat4& mvp, int width, int height, float half_width, const Rgba* outline,
                           float alpha) {
    buildRingRibbons(vertices_, model, loops, outline, alpha);
    if (vertices_.empty()) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform2f(program_.uniform("u_viewport"), static_cast<float>(width), static_cast<float>(height));
    glUniform1f(program_.uniform("u_half_width"), half_width);
    stream_.drawTriangles(std::span<const RingVertex>(vertices_));
}

// A dark edge under each colour band.
std::vector<std::vector<WindowPoint>> RingPass::draw2D(const ViewModel& model, const ImagePlacement& image, int width,
                                                       int height) {
    if (model.rings.empty()) return {};
    RingLoops rings = ringLoops2D(model, image);
    const float half = ringHalfWidth(width, height);
    glDisable(GL_DEPTH_TEST);
    blendOver();
    const glm::mat4 mvp = windowProjection(width, height);
    drawRibbons(model, rings.loops, mvp, width, height, ringOutlineHalfWidth(half), &kRingOutline, 1.0f);
    drawRibbons(model, rings.loops, mvp, width, height, half, nullptr, 1.0f);
    glDisable(GL_BLEND);
    return std::move(rings.windows);
}

std::vector<std::vector<WindowPoint>> RingPass::draw3D(const ViewModel& model, const glm::mat4& mvp, int width,
                                                       int height) {
    if (model.rings.empty()) return {};
    RingLoops rings = ringLoops3D(model, mvp, width, height);
    const float half = ringHalfWidth(width, height);
    blendOver();
    glDepthMask(GL_FALSE);  // the outline and the band lie at one depth: neither may hide the other
    glDisable(GL_DEPTH_TEST);
    drawRibbons(model, rings.loops, mvp, width, height, half, nullptr, kHiddenRingAlpha);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    drawRibbons(model, rings.loops, mvp, width, height, ringOutlineHalfWidth(half), &kRingOutline, 1.0f);
    drawRibbons(model, rings.loops, mvp, width, height, half, nullptr, 1.0f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    return std::move(rings.windows);
}

}  // namespace landsite
