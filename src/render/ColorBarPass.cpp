#include "ColorBarPass.h"

#include <vector>

namespace landsite {

std::string colorBarKey(const ColorBar& bar, int scale) {
    std::string key = bar.title;
    for (double figure : {static_cast<double>(scale), bar.scale ? bar.scale->min : 0.0,
                          bar.scale ? bar.scale->max : 0.0, bar.scale ? bar.scale->threshold.value_or(-1.0) : 0.0}) {
        key.push_back('|');
        key.append(std::to_string(figure));
    }
    return key;
}

ColorBarPass::~ColorBarPass() { glDeleteTextures(1, &texture_); }

void ColorBarPass::draw(const ColorBar& bar, int width, int height, std::span<const WindowRect> avoid,
                        const WindowTexturePass& window) {
    const int scale = colorBarScale(width, height);
    std::string key = colorBarKey(bar, scale);
    if (key != key_ || !texture_) {
        image_ = drawColorBar(bar, scale);
        uploadWindowTexture(texture_, image_.image);
        key_ = std::move(key);
    }
    const ColorBarPlacement place = placeColorBar(image_, width, height, avoid);
    if (!place.visible) return;
    std::vector<UiVertex> v;
    appendWindowRect(v, static_cast<float>(place.x), static_cast<float>(place.y),
                     static_cast<float>(image_.image.width), static_cast<float>(image_.image.height), 0.0f, 1.0f);
    window.draw(texture_, v, width, height);
}

}  // namespace landsite
