#include "RingGeometry.h"

#include <algorithm>
#include <cstddef>

namespace landsite {

void appendRibbon(std::vector<RingVertex>& out, std::span<const glm::vec3> loop, const Rgba& color) {
    static constexpr float corner[6][2] = {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}};
    const std::size_t n = loop.size();
    if (n < 2) return;
    for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3& a = loop[k];
        const glm::vec3& b = loop[(k + 1) % n];
        for (const auto& c : corner)
            out.push_back({{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c[0], c[1]}, {color.r, color.g, color.b, color.a}});
    }
}

float ringHalfWidth(int width, int height) {
    return std::max(1.5f, static_cast<float>(std::min(width, height)) / 320.0f);
}

float ringOutlineHalfWidth(float half) { return half + std::max(1.0f, 0.6f * half); }

RingLoops ringLoops2D(const ViewModel& model, const ImagePlacement& image) {
    RingLoops rings;
    rings.windows.assign(model.rings.size(), {});
    rings.loops.assign(model.rings.size(), {});
    for (std::size_t k = 0; k < model.rings.size(); ++k)
        for (const Eigen::Vector2d& p : model.rings[k].pixels) {
            const WindowPoint w = image.toWindow(static_cast<float>(p.x()) + 0.5f, static_cast<float>(p.y()) + 0.5f);
            rings.windows[k].push_back(w);
            rings.loops[k].emplace_back(w.x, w.y, 0.0f);
        }
    return rings;
}

RingLoops ringLoops3D(const ViewModel& model, const glm::mat4& mvp, int width, int height) {
    RingLoops rings;
    rings.windows.assign(model.rings.size(), {});
    rings.loops.assign(model.rings.size(), {});
    for (std::size_t k = 0; k < model.rings.size(); ++k)
        for (const Eigen::Vector3d& p : model.rings[k].points) {
            rings.loops[k].push_back(toGlm(p));
            const glm::vec4 c = mvp * glm::vec4(rings.loops[k].back(), 1.0f);
            if (c.w > 0.0f)
                rings.windows[k].push_back({(c.x / c.w * 0.5f + 0.5f) * width, (0.5f - c.y / c.w * 0.5f) * height});
        }
    return rings;
}

void buildRingRibbons(std::vector<RingVertex>& out, const ViewModel& model,
                      const std::vector<std::vector<glm::vec3>>& loops, const Rgba* outline, float alpha) {
    out.clear();
    for (std::size_t k = 0; k < loops.size() && k < model.rings.size(); ++k) {
        Rgba color = outline ? *outline : model.rings[k].color;
        if (!outline) color.a = alpha;
        appendRibbon(out, loops[k], color);
    }
}

}  // namespace landsite
