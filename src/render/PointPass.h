#pragma once
// The cloud's points as GL points: the whole cloud (the 3D view, and its cell ids for picking) or
// the points of some cells (the selected cells over the 2D view). Private to the renderer; needs
// the GL context it was made in.
#include <filesystem>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "PassOutput.h"
#include "SceneBuffers.h"
#include "ShaderProgram.h"

namespace landsite {

class PointPass {
public:
    // Compiles shaders/points.vert with points.frag and id.frag.
    explicit PointPass(const std::optional<std::filesystem::path>& shader_dir);

    // The whole cloud, `size` pixels a point; every step-th point when there are more than
    // `max_points` (0: all).
    void drawCloud(const SceneBuffers& scene, const glm::mat4& mvp, float size, int max_points,
                   PassOutput output) const;
    // The points of the cells `cells` (row-major indices), in colour.
    void drawCells(const SceneBuffers& scene, const glm::mat4& mvp, float size, std::span<const int> cells) const;

private:
    // Uses `program` with the point array bound; false, doing nothing, when there are no points.
    bool begin(const ShaderProgram& program, const SceneBuffers& scene, const glm::mat4& mvp, float size) const;

    ShaderProgram colour_program_, id_program_;
};

}  // namespace landsite
