#pragma once
// The top picks' rings, in both views: a ribbon of the ring's medal colour over a dark outline, of
// constant width in window pixels (RingGeometry builds the vertices). Private to the renderer;
// needs the GL context it was made in.
#include <filesystem>
#include <optional>
#include <vector>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "RingGeometry.h"
#include "ShaderProgram.h"
#include "VertexStream.h"

namespace landsite {

class RingPass {
public:
    // Compiles shaders/ring.vert with ring.frag.
    explicit RingPass(const std::optional<std::filesystem::path>& shader_dir);

    // The rings over the 2D view of the image placed at `image`; returns each ring in window
    // pixels, for the labels and the colour bar.
    std::vector<std::vector<WindowPoint>> draw2D(const ViewModel& model, const ImagePlacement& image, int width,
                                                 int height);
    // The rings in 3D through `mvp`, already lifted over the ground (ViewModel): depth tested
    // against the cloud and planes, with a faint pass first so that a ring the cloud hides can be
    // found. Returns each ring in window pixels, as draw2D.
    std::vector<std::vector<WindowPoint>> draw3D(const ViewModel& model, const glm::mat4& mvp, int width, int height);

private:
    void drawRibbons(const ViewModel& model, const std::vector<std::vector<glm::vec3>>& loops, const glm::mat4& mvp,
                     int width, int height, float half_width, const Rgba* outline, float alpha);

    ShaderProgram program_;
    VertexStream stream_;
    std::vector<RingVertex> vertices_;  // scratch
};

}  // namespace landsite
