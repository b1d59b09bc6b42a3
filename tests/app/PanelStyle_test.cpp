// The panel's style in a headless ImGui context: no ini file, its font, rounding and padding
// scaled for a HiDPI screen, its colours.
#include <filesystem>

#include <gtest/gtest.h>

#include "HeadlessImGui.h"
#include "ViewerPanel.h"

namespace landsite::app {
namespace {

TEST(PanelStyle, SizesScaleWithTheScreenAndNothingIsWrittenToAnIniFile) {
    ImGui::CreateContext();
    styleImGui(2.0f);
    const ImGuiIO& io = ImGui::GetIO();
    const ImGuiStyle& style = ImGui::GetStyle();
    EXPECT_EQ(io.IniFilename, nullptr);
    EXPECT_FLOAT_EQ(style.FrameRounding, 8.0f);
    EXPECT_FLOAT_EQ(style.ScrollbarRounding, 12.0f);
    EXPECT_FLOAT_EQ(style.WindowRounding, 0.0f);
    EXPECT_FLOAT_EQ(style.WindowPadding.x, 24.0f);
    EXPECT_FLOAT_EQ(style.WindowPadding.y, 20.0f);
    EXPECT_FLOAT_EQ(style.ItemSpacing.x, 16.0f);
    EXPECT_FLOAT_EQ(style.Colors[ImGuiCol_WindowBg].x, 0.11f);
    EXPECT_FLOAT_EQ(style.Colors[ImGuiCol_TableRowBgAlt].w, 0.03f);
    ASSERT_EQ(io.Fonts->Fonts.Size, 1);
    if (std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")) {
        EXPECT_FLOAT_EQ(io.Fonts->ConfigData[0].SizePixels, 30.0f);  // 15 px at scale 2
    }
    ImGui::DestroyContext();
}

TEST(PanelStyle, AScaleUnderOneIsTakenAsOne) {
    ImGui::CreateContext();
    styleImGui(0.5f);
    EXPECT_FLOAT_EQ(ImGui::GetStyle().FrameRounding, 4.0f);
    EXPECT_FLOAT_EQ(ImGui::GetStyle().FramePadding.x, 8.0f);
    ImGui::DestroyContext();
}

}  // namespace
}  // namespace landsite::app
