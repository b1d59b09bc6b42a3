#include "MarkGeometry.h"

namespace landsite {
namespace {

void appendSquare(std::vector<MarkVertex>& out, const std::array<glm::vec3, 4>& corner, const Rgba& color) {
    static constexpr int kOrder[6] = {0, 1, 2, 0, 2, 3};
    for (int k : kOrder) {
        const glm::vec3& p = corner[static_cast<std::size_t>(k)];
        out.push_back({{p.x, p.y, p.z}, {color.r, color.g, color.b, kMarkAlpha}});
    }
}

}  // namespace

void buildMarks2D(std::vector<MarkVertex>& out, const ViewModel& model, const ImagePlacement& image) {
    out.clear();
    for (const GroundMark& mark : model.marks) {
        if (!mark.has_pixels) continue;
        std::array<glm::vec3, 4> corner;
        for (std::size_t c = 0; c < 4; ++c) {
            const WindowPoint w = image.toWindow(static_cast<float>(mark.pixels[c].x()) + 0.5f,
                                                 static_cast<float>(mark.pixels[c].y()) + 0.5f);
            corner[c] = {w.x, w.y, 0.0f};
        }
        appendSquare(out, corner, mark.color);
    }
}

void buildMarks3D(std::vector<MarkVertex>& out, const ViewModel& model) {
    out.clear();
    for (const GroundMark& mark : model.marks) {
        std::array<glm::vec3, 4> corner;
        for (std::size_t c = 0; c < 4; ++c) corner[c] = toGlm(mark.corners[c]);
        appendSquare(out, corner, mark.color);
    }
}

}  // namespace landsite
