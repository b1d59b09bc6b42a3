#pragma once
// A Dear ImGui context with no window and no renderer: NewFrame to Render runs on the CPU alone,
// so the panel's drawing code can run in a test and its windows be looked up afterwards.
#include <imgui.h>
#include <imgui_internal.h>

namespace landsite::test {

class HeadlessImGui {
public:
    explicit HeadlessImGui(float width = 1000, float height = 700) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(width, height);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the font atlas NewFrame needs
    }
    ~HeadlessImGui() { ImGui::DestroyContext(); }
    HeadlessImGui(const HeadlessImGui&) = delete;
    HeadlessImGui& operator=(const HeadlessImGui&) = delete;

    // Runs `draw` as one frame between NewFrame and Render.
    template <typename Draw>
    void frame(Draw&& draw) {
        ImGui::NewFrame();
        draw();
        ImGui::Render();
    }

    // Runs `draw` as one frame inside a window, as the panel draws its sections.
    template <typename Draw>
    void frameInWindow(Draw&& draw) {
        frame([&] {
            ImGui::Begin("panel");
            draw();
            ImGui::End();
        });
    }

    // A window drawn in the last frame, or null.
    static ImGuiWindow* drawnWindow(const char* name) {
        ImGuiWindow* window = ImGui::FindWindowByName(name);
        return window && window->Active ? window : nullptr;
    }
};

}  // namespace landsite::test
