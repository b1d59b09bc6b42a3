#include "QuadGeometry.h"

#include <algorithm>

#include <glm/gtc/matrix_inverse.hpp>

#include "landsite/render/Camera.h"

namespace landsite {

void appendQuad(std::vector<QuadVertex>& out, const std::array<glm::vec3, 4>& corner,
                const std::array<glm::vec2, 4>& uv, const Rgba& color, float strength, std::uint32_t id,
                float frame) {
    static constexpr float local[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k : {0, 1, 2, 0, 2, 3}) {
        QuadVertex v{};
        v.position[0] = corner[k].x;
        v.position[1] = corner[k].y;
        v.position[2] = corner[k].z;
        v.uv[0] = uv[k].x;
        v.uv[1] = uv[k].y;
        v.local[0] = local[k][0];
        v.local[1] = local[k][1];
        v.color[0] = color.r;
        v.color[1] = color.g;
        v.color[2] = color.b;
        v.color[3] = color.a;
        v.strength = strength;
        v.frame = frame;
        v.id = id;
        out.push_back(v);
    }
}

void buildImageQuads(std::vector<QuadVertex>& out, const ViewModel& model, const ViewState& view,
                     const ImagePlacement& image) {
    out.clear();
    const float iw = static_cast<float>(image.image_width);
    const float ih = static_cast<float>(image.image_height);
    auto rect = [&](float x0, float y0, float x1, float y1, const Rgba& color, float strength, std::uint32_t id,
                    float frame) {
        const WindowPoint a = image.toWindow(x0, y0), b = image.toWindow(x1, y1);
        const std::array<glm::vec3, 4> corner = {glm::vec3(a.x, a.y, 0), glm::vec3(b.x, a.y, 0),
                                                 glm::vec3(b.x, b.y, 0), glm::vec3(a.x, b.y, 0)};
        const std::array<glm::vec2, 4> uv = {glm::vec2(x0 / iw, y0 / ih), glm::vec2(x1 / iw, y0 / ih),
                                             glm::vec2(x1 / iw, y1 / ih), glm::vec2(x0 / iw, y1 / ih)};
        appendQuad(out, corner, uv, color, strength, id, frame);
    };
    // The whole image under the cells, unless they tile it (the binning's cells do): a
    // software GL pays for every pixel drawn twice.
    long long covered = 0;
    for (const CellView& cell : model.cells)
        covered += static_cast<long long>(std::max(cell.pixels.x1 - cell.pixels.x0, 0)) *
                   std::max(cell.pixels.y1 - cell.pixels.y0, 0);
    if (covered != static_cast<long long>(image.image_width) * image.image_height)
        rect(0, 0, iw, ih, Rgba{}, 0.0f, 0, 0.0f);
    const float tint = std::clamp(view.tint_opacity, 0.0f, 1.0f);
    for (const CellView& cell : model.cells) {
        const auto& p = cell.pixels;
        if (p.x1 <= p.x0 || p.y1 <= p.y0) continue;
        float strength = tint * cell.fill.a;
        if (view.color == ColorMode::TopPicks && cell.pick_rank > 0) strength = std::min(1.0f, strength * 1.5f);
        rect(static_cast<float>(p.x0), static_cast<float>(p.y0), static_cast<float>(p.x1), static_cast<float>(p.y1),
             cell.fill, strength, static_cast<std::uint32_t>(cell.index + 1), cell.selected ? kSelectionFramePx : 0.0f);
    }
}

void buildPlaneQuads(std::vector<QuadVertex>& out, const ViewModel& model, std::span<const CellResult> cells,
                     std::span<const PlanePatch> patches, std::span<const int> which, bool show_selection,
                     const CameraPose& pose) {
    out.clear();
    const glm::mat4 to_world = glm::inverse(viewMatrix(pose));
    const glm::vec3 eye = glm::vec3(to_world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 backwards = glm::vec3(to_world * glm::vec4(0, 0, 1, 0));  // towards the eye
    for (int k : which) {
        const CellView& cell = model.cells[static_cast<std::size_t>(k)];
        const CellResult& result = cells[static_cast<std::size_t>(k)];
        if (!result.has_plane || static_cast<std::size_t>(k) >= patches.size()) continue;
        glm::vec3 shift(0.0f);
        const glm::vec3 n = toGlm(result.normal);
        const float lift = static_cast<float>(planeLiftM(result));
        if (lift > 0.0f && glm::dot(n, n) > 0.5f) {
            const glm::vec3 to_eye = pose.perspective ? eye - toGlm(result.centroid) : backwards;
            shift = (glm::dot(n, to_eye) >= 0.0f ? lift : -lift) * n;
        }
        const Rgba color = show_selection && cell.selected ? kSelectedColor : cell.fill;
        for (const PatchQuad& quad : patches[static_cast<std::size_t>(k)]) {
            const std::array<glm::vec3, 4> corner = {toGlm(quad[0]) + shift, toGlm(quad[1]) + shift,
                                                     toGlm(quad[2]) + shift, toGlm(quad[3]) + shift};
            appendQuad(out, corner, {}, color, 1.0f, static_cast<std::uint32_t>(k + 1));
        }
    }
}

}  // namespace landsite
