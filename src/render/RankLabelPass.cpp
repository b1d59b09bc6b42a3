#include "RankLabelPass.h"

#include "WindowGeometry.h"

namespace landsite {

RankLabelPass::~RankLabelPass() { glDeleteTextures(1, &texture_); }

void RankLabelPass::draw(const ViewModel& model, std::span<const std::vector<WindowPoint>> ring_windows, int width,
                         int height, const WindowTexturePass& window) {
    if (model.rings.empty()) return;
    const int scale = rankLabelScale(width, height);
    if (!texture_ || scale != scale_) {
        const RgbaImage atlas = rankLabelAtlas(scale);
        label_width_ = atlas.width / kTopPickCount;
        label_height_ = atlas.height;
        uploadWindowTexture(texture_, atlas);
        scale_ = scale;
    }
    window.draw(texture_, rankLabelRects(model, ring_windows, label_width_, label_height_, width, height), width,
                height);
}

}  // namespace landsite
