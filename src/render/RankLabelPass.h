#pragma once
// Each top pick's rank beside its ring, from one texture holding the labels of ranks
// 1..kTopPickCount (rankLabelAtlas), remade when the window's label scale changes. Private to the
// renderer; needs the GL context it was made in.
#include <span>
#include <vector>

#include <epoxy/gl.h>

#include "WindowTexturePass.h"
#include "landsite/render/RankLabel.h"
#include "landsite/render/ViewModel.h"

namespace landsite {

class RankLabelPass {
public:
    RankLabelPass() = default;
    ~RankLabelPass();
    RankLabelPass(const RankLabelPass&) = delete;
    RankLabelPass& operator=(const RankLabelPass&) = delete;

    // Labels the rings of `model` seen at `ring_windows` (RingLoops::windows) in a width x height
    // window; nothing without rings.
    void draw(const ViewModel& model, std::span<const std::vector<WindowPoint>> ring_windows, int width, int height,
              const WindowTexturePass& window);

    // One label's size as last drawn, in window pixels (0 before any).
    int labelWidth() const { return label_width_; }
    int labelHeight() const { return label_height_; }

private:
    GLuint texture_ = 0;
    int scale_ = 0, label_width_ = 0, label_height_ = 0;  // what texture_ holds
};

}  // namespace landsite
