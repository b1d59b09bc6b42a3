#pragma once
// Textured rectangles in window pixels over whatever is drawn, blended by the texture's alpha: the
// colour bar and the rank labels (WindowGeometry builds the rectangles). Private to the renderer;
// needs the GL context it was made in.
#include <filesystem>
#include <optional>
#include <vector>

#include <epoxy/gl.h>

#include "ShaderProgram.h"
#include "VertexStream.h"
#include "WindowGeometry.h"
#include "landsite/render/BitmapFont.h"

namespace landsite {

class WindowTexturePass {
public:
    // Compiles shaders/ui.vert with ui.frag.
    explicit WindowTexturePass(const std::optional<std::filesystem::path>& shader_dir);

    // Draws `vertices` (appendWindowRect) showing `texture` over a width x height window.
    void draw(GLuint texture, const std::vector<UiVertex>& vertices, int width, int height) const;

private:
    ShaderProgram program_;
    VertexStream stream_;
};

// Uploads `image` into `texture` (made when 0), sampled texel for texel: a window texture is drawn
// at whole pixels, its size.
void uploadWindowTexture(GLuint& texture, const RgbaImage& image);

}  // namespace landsite
