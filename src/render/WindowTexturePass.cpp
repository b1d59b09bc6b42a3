#include "WindowTexturePass.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "ViewTransforms.h"

namespace landsite {

WindowTexturePass::WindowTexturePass(const std::optional<std::filesystem::path>& shader_dir)
    : program_(loadProgram("ui.vert", "ui.frag", shader_dir)), stream_(sizeof(UiVertex)) {
    stream_.floats(0, 2, offsetof(UiVertex, position)).floats(1, 2, offsetof(UiVertex, uv));
}

void WindowTexturePass::draw(GLuint texture, const std::vector<UiVertex>& vertices, int width, int height) const {
    if (vertices.empty()) return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(windowProjection(width, height)));
    glUniform1i(program_.uniform("u_texture"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    stream_.drawTriangles(std::span<const UiVertex>(vertices));
    glDisable(GL_BLEND);
}

void uploadWindowTexture(GLuint& texture, const RgbaImage& image) {
    if (!texture) glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace landsite
