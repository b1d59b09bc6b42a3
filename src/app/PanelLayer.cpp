#include "PanelLayer.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include <epoxy/gl.h>
#include <backends/imgui_impl_opengl3.h>

namespace landsite::app {

namespace {

template <typename T>
void appendBytes(std::vector<unsigned char>& out, const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

// A draw data holding `lists` of `whole`, over `display_width` of its display.
ImDrawData subset(const ImDrawData& whole, std::vector<ImDrawList*>& lists, float display_width) {
    ImDrawData part = whole;
    part.CmdLists = lists.data();
    part.CmdListsCount = static_cast<int>(lists.size());
    part.TotalIdxCount = part.TotalVtxCount = 0;
    for (const ImDrawList* list : lists) {
        part.TotalIdxCount += list->IdxBuffer.Size;
        part.TotalVtxCount += list->VtxBuffer.Size;
    }
    part.DisplaySize.x = display_width;
    return part;
}

void fillStrip(int strip_px, int fb_h, const float background[3]) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, strip_px, fb_h);
    glClearColor(background[0], background[1], background[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace

DrawListSplit splitAtStrip(const ImDrawData& data, int strip_px) {
    // By the vertices, not the commands' clip rectangles: a window's background and border are
    // clipped to the whole display. In framebuffer pixels, which are sampled at their centres: a
    // triangle that ends half a pixel past the strip (the anti-aliased fringe of the panel's
    // edge, whose alpha is 0 there) covers none of the view's pixels.
    constexpr float kHalfPixel = 0.5f + 1e-3f;  // and float's rounding of the fringe's offset
    const float scale = data.FramebufferScale.x > 0 ? data.FramebufferScale.x : 1.0f;
    const float strip = static_cast<float>(strip_px);
    DrawListSplit split;
    bool rest_reaches_strip = false;  // a list of the rest, drawn so far, has pixels in the strip
    for (int k = 0; k < data.CmdListsCount; ++k) {
        ImDrawList* list = data.CmdLists[k];
        float left = std::numeric_limits<float>::infinity(), right = -left;
        for (const ImDrawVert& v : list->VtxBuffer) {
            const float x = (v.pos.x - data.DisplayPos.x) * scale;
            left = std::min(left, x);
            right = std::max(right, x);
        }
        if (strip_px > 0 && right <= strip + kHalfPixel) {
            split.strip.push_back(list);
            if (rest_reaches_strip) split.cacheable = false;
        } else {
            split.rest.push_back(list);
            rest_reaches_strip = rest_reaches_strip || left < strip - kHalfPixel;
        }
    }
    return split;
}

void drawSignature(const ImDrawData& data, const std::vector<ImDrawList*>& lists, std::vector<unsigned char>& out) {
    out.clear();
    const float display[4] = {data.DisplaySize.x, data.DisplaySize.y, data.FramebufferScale.x, data.FramebufferScale.y};
    appendBytes(out, display, 4);
    for (const ImDrawList* list : lists) {
        const int sizes[3] = {list->VtxBuffer.Size, list->IdxBuffer.Size, list->CmdBuffer.Size};
        appendBytes(out, sizes, 3);
        appendBytes(out, list->VtxBuffer.Data, static_cast<std::size_t>(list->VtxBuffer.Size));
        appendBytes(out, list->IdxBuffer.Data, static_cast<std::size_t>(list->IdxBuffer.Size));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            // Field by field: the struct's padding is not the frame's.
            appendBytes(out, &cmd.ClipRect, 1);
            appendBytes(out, &cmd.TextureId, 1);
            const unsigned counts[3] = {cmd.VtxOffset, cmd.IdxOffset, cmd.ElemCount};
            appendBytes(out, counts, 3);
            appendBytes(out, &cmd.UserCallback, 1);
        }
    }
}

void PanelLayer::draw(const ImDrawData& data, int strip_px, int fb_h, const float background[3]) {
    GLint destination = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
    const float scale = data.FramebufferScale.x > 0 ? data.FramebufferScale.x : 1.0f;
    // The whole frame into the destination, as without a layer.
    auto drawDirectly = [&] {
        valid_ = false;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(destination));
        if (strip_px > 0) fillStrip(strip_px, fb_h, background);
        ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&data));
    };
    DrawListSplit split = splitAtStrip(data, strip_px);
    if (strip_px <= 0 || !split.cacheable) return drawDirectly();
    ImDrawData strip = subset(data, split.strip, strip_px / scale);
    drawSignature(strip, split.strip, next_signature_);
    const bool same_size = cache_.drawFramebuffer() && cache_.width() == strip_px && cache_.height() == fb_h;
    if (valid_ && same_size && next_signature_ == signature_) {
        ++reuses_;
    } else {
        // No framebuffer for the cache on this driver: the panel is drawn every frame.
        if (!same_size && !cache_.allocate(strip_px, fb_h, 0, false)) return drawDirectly();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, cache_.drawFramebuffer());
        fillStrip(strip_px, fb_h, background);
        ImGui_ImplOpenGL3_RenderDrawData(&strip);
        signature_.swap(next_signature_);
        valid_ = true;
        ++redraws_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, cache_.drawFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(destination));
    glBlitFramebuffer(0, 0, strip_px, fb_h, 0, 0, strip_px, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(destination));
    if (split.rest.empty()) return;
    ImDrawData rest = subset(data, split.rest, data.DisplaySize.x);
    ImGui_ImplOpenGL3_RenderDrawData(&rest);
}

}  // namespace landsite::app
