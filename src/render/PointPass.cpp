#include "PointPass.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

namespace landsite {

PointPass::PointPass(const std::optional<std::filesystem::path>& shader_dir)
    : colour_program_(loadProgram("points.vert", "points.frag", shader_dir)),
      id_program_(loadProgram("points.vert", "id.frag", shader_dir)) {}

bool PointPass::begin(const ShaderProgram& program, const SceneBuffers& scene, const glm::mat4& mvp,
                      float size) const {
    if (scene.pointCount() == 0) return false;
    program.use();
    glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform1f(program.uniform("u_point_size"), std::clamp(size, 1.0f, 64.0f));
    glEnable(GL_PROGRAM_POINT_SIZE);
    glBindVertexArray(scene.pointArray());
    return true;
}

void PointPass::drawCloud(const SceneBuffers& scene, const glm::mat4& mvp, float size, int max_points,
                          PassOutput output) const {
    if (!begin(output == PassOutput::CellIds ? id_program_ : colour_program_, scene, mvp, size)) return;
    const GLsizei n = scene.pointCount();
    // Mesa caps a vertex stride at 2048 bytes: past that the budget is exceeded.
    constexpr GLsizei kMaxStep = 2048 / sizeof(PointVertex);
    const GLsizei step = max_points > 0 ? std::min((n + max_points - 1) / max_points, kMaxStep) : 1;
    if (step > 1) scene.setPointStride(step);  // reads every step-th vertex
    glDrawArrays(GL_POINTS, 0, n / step);
    if (step > 1) scene.setPointStride(1);
    glBindVertexArray(0);
}

void PointPass::drawCells(const SceneBuffers& scene, const glm::mat4& mvp, float size,
                          std::span<const int> cells) const {
    if (!begin(colour_program_, scene, mvp, size)) return;
    for (int k : cells)
        if (k < scene.cellTotal() && scene.cellCount(k) > 0)
            glDrawArrays(GL_POINTS, scene.cellFirst(k), scene.cellCount(k));
    glBindVertexArray(0);
}

}  // namespace landsite
