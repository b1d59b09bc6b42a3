#include "PanelLayer.h"

#include <memory>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>
#include <backends/imgui_impl_opengl3.h>

#include "HeadlessImGui.h"
#include "ViewerPanel.h"
#include "common/SkipOrFail.h"
#include "landsite/headless/OffscreenContext.h"

namespace landsite::app {
namespace {

using test::HeadlessImGui;

constexpr float kWidth = 400, kHeight = 240, kStrip = 160;
constexpr float kBackground[3] = {0.09f, 0.10f, 0.12f};

// ImGui with the viewer's style, whose windows have no border: the default one's anti-aliased
// border reaches a pixel and a half past a window, into the view's first column.
struct StyledImGui : HeadlessImGui {
    StyledImGui(float width, float height) : HeadlessImGui(width, height) {
        styleImGui(1.0f);
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // the style's font, built
    }
};

// A window at (x, y) of w x h holding a line of text, as the panel's and the overlays' are.
void window(const char* name, float x, float y, float w, float h, const std::string& text) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
    ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(text.c_str());
    ImGui::Button("a button");
    ImGui::End();
}

// The viewer's frame in little: the panel down the left strip, an overlay over the view.
void panelAndOverlay(const std::string& panel_text, const std::string& overlay_text) {
    window("panel", 0, 0, kStrip, kHeight, panel_text);
    window("overlay", 220, 180, 150, 50, overlay_text);
}

int listIndex(const ImDrawData& data, const ImDrawList* list) {
    for (int k = 0; k < data.CmdListsCount; ++k)
        if (data.CmdLists[k] == list) return k;
    return -1;
}

TEST(SplitAtStrip, ThePanelGoesToTheStripAndAnOverlayOverTheViewDoesNot) {
    StyledImGui imgui(kWidth, kHeight);
    for (int frame = 0; frame < 2; ++frame) imgui.frame([] { panelAndOverlay("panel", "overlay"); });
    const ImDrawData& data = *ImGui::GetDrawData();
    ASSERT_EQ(data.CmdListsCount, 2);
    const DrawListSplit split = splitAtStrip(data, static_cast<int>(kStrip));
    ASSERT_EQ(split.strip.size(), 1u);
    ASSERT_EQ(split.rest.size(), 1u);
    EXPECT_EQ(listIndex(data, split.strip[0]), 0);
    EXPECT_EQ(listIndex(data, split.rest[0]), 1);
    EXPECT_TRUE(split.cacheable);
    // No strip (the panel hidden): everything is drawn directly.
    EXPECT_TRUE(splitAtStrip(data, 0).strip.empty());
}

TEST(SplitAtStrip, AWindowReachingIntoTheStripIsNotCachedWhenTheStripIsDrawnOverIt) {
    StyledImGui imgui(kWidth, kHeight);
    // "behind" is drawn first and reaches 40 px into the strip; the panel is focused after it,
    // so the panel lies over it there.
    auto draw = [] {
        window("behind", kStrip - 40, 20, 120, 60, "behind");
        window("panel", 0, 0, kStrip, kHeight, "panel");
    };
    for (int frame = 0; frame < 2; ++frame) imgui.frame(draw);
    imgui.frame([&] {
        draw();
        ImGui::SetWindowFocus("panel");
    });
    imgui.frame(draw);
    const ImDrawData& data = *ImGui::GetDrawData();
    ASSERT_EQ(data.CmdListsCount, 2);
    const DrawListSplit split = splitAtStrip(data, static_cast<int>(kStrip));
    ASSERT_EQ(split.rest.size(), 1u);
    ASSERT_EQ(listIndex(data, split.rest[0]), 0);  // "behind", first
    EXPECT_FALSE(split.cacheable);
    // Over the panel instead (focused last), it is drawn after the strip's copy: cacheable.
    imgui.frame([&] {
        draw();
        ImGui::SetWindowFocus("behind");
    });
    imgui.frame(draw);
    const DrawListSplit over = splitAtStrip(*ImGui::GetDrawData(), static_cast<int>(kStrip));
    EXPECT_EQ(listIndex(*ImGui::GetDrawData(), over.rest[0]), 1);
    EXPECT_TRUE(over.cacheable);
}

TEST(DrawSignature, IsTheSameForTheSameFrameAndChangesWithItsText) {
    StyledImGui imgui(kWidth, kHeight);
    auto signature = [&](const std::string& text) {
        imgui.frame([&] { panelAndOverlay(text, "overlay"); });
        const DrawListSplit split = splitAtStrip(*ImGui::GetDrawData(), static_cast<int>(kStrip));
        std::vector<unsigned char> bytes;
        drawSignature(*ImGui::GetDrawData(), split.strip, bytes);
        return bytes;
    };
    signature("12.5 ms");
    const std::vector<unsigned char> first = signature("12.5 ms");
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(signature("12.5 ms"), first);
    EXPECT_NE(signature("12.6 ms"), first);
}

// The layer against ImGui drawing the same frame directly, read back from an EGL framebuffer.
class PanelLayerPixels : public ::testing::Test {
protected:
    void SetUp() override {
        try {
            context_ = std::make_unique<OffscreenContext>(
                OffscreenOptions{static_cast<int>(kWidth), static_cast<int>(kHeight), 0});
        } catch (const EglUnavailable& e) {
            LANDSITE_SKIP_OR_FAIL("no EGL on this machine: " << e.what());
        }
        imgui_ = std::make_unique<StyledImGui>(kWidth, kHeight);
        ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
        backend_ = true;
    }
    void TearDown() override {
        layer_.reset();  // its framebuffer goes while the context is current
        if (backend_) ImGui_ImplOpenGL3_Shutdown();
        imgui_.reset();
        context_.reset();
    }

    // A framebuffer `scale` pixels to ImGui's unit, as on a high-density display.
    void useScale(int scale) {
        scale_ = scale;
        context_->resize(static_cast<int>(kWidth) * scale, static_cast<int>(kHeight) * scale);
        ImGui::GetIO().DisplayFramebufferScale = ImVec2(static_cast<float>(scale), static_cast<float>(scale));
    }

    // The view's stand-in: a colour over the whole framebuffer, as the view's copy leaves it
    // before ImGui draws (the strip holds the last frame's view, which the layer must cover).
    void viewColour(float r, float g, float b) {
        context_->bind();
        glViewport(0, 0, static_cast<int>(kWidth) * scale_, static_cast<int>(kHeight) * scale_);
        glClearColor(r, g, b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    std::vector<std::uint8_t> frame(const std::string& panel_text, const std::string& overlay_text, bool layered) {
        ImGui_ImplOpenGL3_NewFrame();
        imgui_->frame([&] { panelAndOverlay(panel_text, overlay_text); });
        viewColour(0.8f, 0.3f, 0.1f);
        if (layered) {
            layer_->draw(*ImGui::GetDrawData(), static_cast<int>(kStrip) * scale_, static_cast<int>(kHeight) * scale_,
                         kBackground);
        } else {
            // What the window did before the layer: the strip cleared, then everything drawn.
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, 0, static_cast<int>(kStrip) * scale_, static_cast<int>(kHeight) * scale_);
            glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glDisable(GL_SCISSOR_TEST);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        }
        return context_->readRgb();
    }

    std::unique_ptr<OffscreenContext> context_;
    std::unique_ptr<StyledImGui> imgui_;
    bool backend_ = false;
    int scale_ = 1;
    std::unique_ptr<PanelLayer> layer_ = std::make_unique<PanelLayer>();
};

int differingPixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int count = 0;
    for (std::size_t k = 0; k + 2 < a.size() && k + 2 < b.size(); k += 3)
        count += a[k] != b[k] || a[k + 1] != b[k + 1] || a[k + 2] != b[k + 2];
    return count + static_cast<int>(a.size() != b.size());
}

TEST_F(PanelLayerPixels, DrawsWhatImGuiDrawsAndRedrawsOnlyWhenThePanelChanges) {
    frame("Frame 12.5 ms", "overlay 1", false);  // ImGui's first frame lays the windows out
    const std::vector<std::uint8_t> direct = frame("Frame 12.5 ms", "overlay 1", false);
    const std::vector<std::uint8_t> first = frame("Frame 12.5 ms", "overlay 1", true);
    EXPECT_EQ(layer_->redraws(), 1);
    EXPECT_EQ(differingPixels(first, direct), 0);

    // The same panel: copied, not drawn, and still the same picture.
    const std::vector<std::uint8_t> again = frame("Frame 12.5 ms", "overlay 1", true);
    EXPECT_EQ(layer_->redraws(), 1);
    EXPECT_EQ(layer_->reuses(), 1);
    EXPECT_EQ(differingPixels(again, direct), 0);

    // The overlay over the view changes: drawn every frame, so it shows without a redraw.
    const std::vector<std::uint8_t> overlay_direct = frame("Frame 12.5 ms", "overlay 2", false);
    const std::vector<std::uint8_t> overlay_layered = frame("Frame 12.5 ms", "overlay 2", true);
    EXPECT_EQ(layer_->redraws(), 1);
    EXPECT_GT(differingPixels(overlay_direct, direct), 0);
    EXPECT_EQ(differingPixels(overlay_layered, overlay_direct), 0);

    // The panel's text changes: drawn again, and the new text shows.
    const std::vector<std::uint8_t> changed_direct = frame("Frame 99.9 ms", "overlay 2", false);
    const std::vector<std::uint8_t> changed = frame("Frame 99.9 ms", "overlay 2", true);
    EXPECT_EQ(layer_->redraws(), 2);
    EXPECT_GT(differingPixels(changed_direct, overlay_direct), 0);
    EXPECT_EQ(differingPixels(changed, changed_direct), 0);
}

// Two framebuffer pixels to ImGui's unit: the strip is twice as many pixels, and the panel's
// copy still lands pixel for pixel where ImGui draws it.
TEST_F(PanelLayerPixels, IsTheSameOnAHighDensityDisplay) {
    useScale(2);
    frame("Frame 12.5 ms", "overlay 1", false);
    const std::vector<std::uint8_t> direct = frame("Frame 12.5 ms", "overlay 1", false);
    ASSERT_EQ(direct.size(), static_cast<std::size_t>(kWidth * 2 * kHeight * 2 * 3));
    const std::vector<std::uint8_t> first = frame("Frame 12.5 ms", "overlay 1", true);
    const std::vector<std::uint8_t> again = frame("Frame 12.5 ms", "overlay 1", true);
    EXPECT_EQ(layer_->redraws(), 1);
    EXPECT_EQ(layer_->reuses(), 1);
    EXPECT_EQ(differingPixels(first, direct), 0);
    EXPECT_EQ(differingPixels(again, direct), 0);
}

}  // namespace
}  // namespace landsite::app
