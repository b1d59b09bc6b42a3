// The key table's gap between Table 1's rows and the viewer's own, the help overlay's size, and
// the overlay in a headless ImGui frame.
#include "PanelKeyTable.h"

#include <gtest/gtest.h>

#include "HeadlessImGui.h"

namespace landsite::app {
namespace {

TEST(PanelKeyTable, TheGapComesBeforeTheFirstOfTheViewersOwnKeys) {
    const auto bindings = keyBindings();
    const std::size_t gap = firstViewerOwnBinding(bindings);
    ASSERT_GT(gap, 0u);
    ASSERT_LT(gap, bindings.size());
    for (std::size_t k = 0; k < gap; ++k) EXPECT_TRUE(bindings[k].from_table1) << bindings[k].input;
    EXPECT_FALSE(bindings[gap].from_table1) << bindings[gap].input;

    const KeyBinding only_table1[] = {{"A", "a", true}, {"B", "b", true}};
    EXPECT_EQ(firstViewerOwnBinding(only_table1), 2u) << "no gap";
    const KeyBinding none_of_table1[] = {{"A", "a", false}};
    EXPECT_EQ(firstViewerOwnBinding(none_of_table1), 0u);
}

TEST(PanelKeyTable, TheHelpOverlayIs40By44FontsLessAMarginButNeverUnder200By150) {
    const OverlaySize roomy = helpOverlaySize(15, 1000, 900);
    EXPECT_FLOAT_EQ(roomy.width, 600);   // 40 fonts
    EXPECT_FLOAT_EQ(roomy.height, 660);  // 44 fonts
    const OverlaySize tight = helpOverlaySize(15, 500, 400);
    EXPECT_FLOAT_EQ(tight.width, 470);   // a font's margin each side
    EXPECT_FLOAT_EQ(tight.height, 370);
    const OverlaySize tiny = helpOverlaySize(15, 100, 100);
    EXPECT_FLOAT_EQ(tiny.width, 200);
    EXPECT_FLOAT_EQ(tiny.height, 150);
}

TEST(PanelKeyTable, TheHelpOverlayIsDrawnCentredOverTheViewOnlyWhileHelpIsOn) {
    test::HeadlessImGui imgui(1000, 700);
    ViewState view;
    const char* kName = "Keys and mouse  (H to close)";
    imgui.frame([&] { drawHelpOverlay(view, 360, 640, 700); });
    EXPECT_EQ(test::HeadlessImGui::drawnWindow(kName), nullptr);

    view.show_help = true;
    imgui.frame([&] { drawHelpOverlay(view, 360, 640, 700); });
    const ImGuiWindow* window = test::HeadlessImGui::drawnWindow(kName);
    ASSERT_NE(window, nullptr);
    const OverlaySize size = helpOverlaySize(ImGui::GetFontSize(), 640, 700);
    EXPECT_FLOAT_EQ(window->Size.x, size.width);
    EXPECT_FLOAT_EQ(window->Size.y, size.height);
    EXPECT_FLOAT_EQ(window->Pos.x + window->Size.x / 2, 360 + 320);
    EXPECT_TRUE(view.show_help);
}

TEST(PanelKeyTable, TheKeyTableFitsInAPanelSection) {
    test::HeadlessImGui imgui;
    float height = 0;
    imgui.frameInWindow([&] {
        const float top = ImGui::GetCursorPosY();
        drawKeyTable(0);
        height = ImGui::GetCursorPosY() - top;
    });
    // A row a key at least, and the gap.
    EXPECT_GT(height, keyBindings().size() * ImGui::GetTextLineHeight());
}

}  // namespace
}  // namespace landsite::app
