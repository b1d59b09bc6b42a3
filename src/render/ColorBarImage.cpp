#include "landsite/render/ColorBarImage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace landsite {
namespace {

constexpr Rgba kPanel{0.0f, 0.0f, 0.0f, 0.62f};
constexpr Rgba kText{0.95f, 0.95f, 0.95f, 1.0f};
constexpr Rgba kFrame{0.85f, 0.85f, 0.85f, 1.0f};

}  // namespace

std::string formatTick(double value) {
    char text[32];
    const double rounded = std::round(value * 10.0) / 10.0;
    if (std::fabs(rounded - std::round(rounded)) < 1e-9)
        std::snprintf(text, sizeof text, "%.0f", rounded == 0.0 ? 0.0 : rounded);
    else
        std::snprintf(text, sizeof text, "%.1f", rounded);
    return text;
}

ColorBarImage drawColorBar(const ColorBar& bar, int scale) {
    const int s = std::max(scale, 1);
    const int pad = 6 * s, line = 11 * s;
    ColorBarImage out;

    // Measure first, then draw into a panel of exactly that size.
    int content_w = textWidth(bar.title, s);
    int content_h = kGlyphHeight * s;
    const int grad_w = 14 * s, grad_h = 100 * s, label_gap = 4 * s;
    std::string top, bottom, limit;
    if (bar.scale) {
        top = formatTick(bar.scale->max);
        bottom = formatTick(bar.scale->min);
        if (bar.scale->threshold) limit = "LIMIT " + formatTick(*bar.scale->threshold);
        const int labels = std::max({textWidth(top, s), textWidth(bottom, s), textWidth(limit, s)});
        content_w = std::max(content_w, grad_w + label_gap + labels);
        content_h += line / 2 + grad_h + s;
    }
    const int swatch_w = 10 * s;
    for (const ColorBar::Swatch& sw : bar.swatches) {
        content_w = std::max(content_w, swatch_w + label_gap + textWidth(sw.label, s));
        content_h += line;
    }
    out.image = RgbaImage(content_w + 2 * pad, content_h + 2 * pad);
    RgbaImage& img = out.image;
    img.fill(0, 0, img.width, img.height, kPanel);
    drawText(img, pad, pad, bar.title, kText, s);
    int y = pad + kGlyphHeight * s + line / 2;

    if (bar.scale) {
        const int x0 = pad + s, x1 = x0 + grad_w - 2 * s;  // room for the frame either side
        const int y0 = y + s, y1 = y0 + grad_h - 2 * s;
        img.fill(x0 - s, y0 - s, x1 + s, y1 + s, kFrame);
        for (int row = y0; row < y1; ++row) {
            const double t = 1.0 - static_cast<double>(row - y0) / std::max(y1 - y0 - 1, 1);
            img.fill(x0, row, x1, row + 1, viridis(t));
        }
        out.bar_x0 = x0;
        out.bar_x1 = x1;
        out.bar_y0 = y0;
        out.bar_y1 = y1;
        const int label_x = x1 + s + label_gap;
        const int glyph_h = kGlyphHeight * s;
        drawText(img, label_x, y0, top, kText, s);
        drawText(img, label_x, y1 - glyph_h, bottom, kText, s);
        if (bar.scale->threshold) {
            const double pos = bar.scale->position(*bar.scale->threshold);
            const int ty = y0 + static_cast<int>(std::lround((1.0 - pos) * (y1 - y0 - 1)));
            out.threshold_y = ty;
            // A white tick across the gradient with dark edges, so it reads on yellow and purple.
            img.fill(x0 - 3 * s, ty - s, x1 + 3 * s, ty + s + 1, {0.0f, 0.0f, 0.0f, 1.0f});
            img.fill(x0 - 3 * s, ty, x1 + 3 * s, ty + 1, {1.0f, 1.0f, 1.0f, 1.0f});
            const int text_y = std::clamp(ty - glyph_h / 2, y0 + glyph_h + s, y1 - 2 * glyph_h - s);
            if (text_y + glyph_h <= y1 - glyph_h) drawText(img, label_x, text_y, limit, kText, s);
        }
        y += grad_h + s;
    }
    for (const ColorBar::Swatch& sw : bar.swatches) {
        img.fill(pad, y, pad + swatch_w, y + kGlyphHeight * s, kFrame);
        img.fill(pad + s, y + s, pad + swatch_w - s, y + (kGlyphHeight - 1) * s, sw.color);
        drawText(img, pad + swatch_w + label_gap, y, sw.label, kText, s);
        y += line;
    }
    return out;
}

int colorBarScale(int width, int height) { return height >= 700 && width >= 500 ? 2 : 1; }

ColorBarPlacement placeColorBar(const ColorBarImage& bar, int width, int height,
                                std::span<const WindowRect> avoid) {
    const int w = bar.image.width, h = bar.image.height;
    ColorBarPlacement best;
    best.visible = w > 0 && w + 2 * kColorBarMargin <= width && h + 2 * kColorBarMargin <= height;
    const int left = kColorBarMargin, right = width - kColorBarMargin - w;
    const int top = kColorBarMargin, bottom = height - kColorBarMargin - h;
    best.x = right;
    best.y = top;
    if (!best.visible || avoid.empty()) return best;
    double least = -1;
    for (const auto& [x, y] : {std::pair{right, top}, std::pair{right, bottom}, std::pair{left, top},
                               std::pair{left, bottom}}) {
        double covered = 0;
        for (const WindowRect& r : avoid) {
            const double ox = std::min<double>(r.x1, x + w) - std::max<double>(r.x0, x);
            const double oy = std::min<double>(r.y1, y + h) - std::max<double>(r.y0, y);
            if (ox > 0 && oy > 0) covered += ox * oy;
        }
        if (least < 0 || covered < least) {
            least = covered;
            best.x = x;
            best.y = y;
        }
        if (covered == 0) break;
    }
    return best;
}

}  // namespace landsite
