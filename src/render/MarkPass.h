#pragma once
// The nearest miss's blocking map cells, in both views: flat squares of their reason's colour,
// blended over the image (2D) or the cloud (3D, depth tested so that what stands in front hides
// them). Private to the renderer; needs the GL context it was made in.
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "MarkGeometry.h"
#include "ShaderProgram.h"
#include "VertexStream.h"

namespace landsite {

class MarkPass {
public:
    // Compiles shaders/mark.vert with ring.frag (a colour as it is).
    explicit MarkPass(const std::optional<std::filesystem::path>& shader_dir);

    void draw2D(const ViewModel& model, const ImagePlacement& image, int width, int height);
    void draw3D(const ViewModel& model, const glm::mat4& mvp);

private:
    void drawVertices(const glm::mat4& mvp);

    ShaderProgram program_;
    VertexStream stream_;
    std::vector<MarkVertex> vertices_;  // scratch
};

}  // namespace landsite
