#include "landsite/render/RankLabel.h"

#include <algorithm>
#include <string_view>
#include <vector>

namespace landsite {
namespace {

constexpr Rgba kLabelPanel{0.0f, 0.0f, 0.0f, 0.75f};
constexpr int kPanelWidth = 9, kPanelHeight = 11;  // font pixels: a glyph and two all round

}  // namespace

RgbaImage drawRankLabel(int rank, const Rgba& color, int scale) {
    const int s = std::max(scale, 1);
    RgbaImage image(kPanelWidth * s, kPanelHeight * s);
    image.fill(0, 0, image.width, image.height, kLabelPanel);
    const char glyph = rank >= 1 && rank <= 9 ? static_cast<char>('0' + rank) : '\x01';  // '\x01': the box
    drawText(image, (kPanelWidth - kGlyphWidth) / 2 * s, (kPanelHeight - kGlyphHeight) / 2 * s,
             std::string_view(&glyph, 1), color, s);
    return image;
}

RgbaImage rankLabelAtlas(int scale) {
    std::vector<RgbaImage> labels;
    for (int k = 0; k < kTopPickCount; ++k) labels.push_back(drawRankLabel(k + 1, kPickColors[k], scale));
    const int label_width = labels[0].width, label_height = labels[0].height;
    RgbaImage atlas(label_width * kTopPickCount, label_height);
    for (int k = 0; k < kTopPickCount; ++k)
        for (int y = 0; y < label_height; ++y)
            std::copy(labels[k].at(0, y), labels[k].at(0, y) + 4 * label_width, atlas.at(k * label_width, y));
    return atlas;
}

int rankLabelScale(int width, int height) { return height >= 700 && width >= 500 ? 4 : 2; }

std::optional<WindowPoint> placeRankLabel(std::span<const WindowPoint> ring, int label_w, int label_h, int width,
                                          int height) {
    const auto in_view = [&](const WindowPoint& p) { return p.x >= 0 && p.y >= 0 && p.x < width && p.y < height; };
    if (std::none_of(ring.begin(), ring.end(), in_view)) return std::nullopt;
    const WindowPoint* corner = &ring.front();
    for (const WindowPoint& p : ring)
        if (p.x - p.y > corner->x - corner->y) corner = &p;
    const float gap = static_cast<float>(std::max(label_h / 5, 2));
    WindowPoint at{corner->x + gap, corner->y - gap - static_cast<float>(label_h)};
    at.x = std::clamp(at.x, 0.0f, std::max(static_cast<float>(width - label_w), 0.0f));
    at.y = std::clamp(at.y, 0.0f, std::max(static_cast<float>(height - label_h), 0.0f));
    return at;
}

}  // namespace landsite
