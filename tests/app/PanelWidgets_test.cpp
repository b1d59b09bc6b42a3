// The panel's shared widgets in a headless ImGui frame: the row label's column and the gap.
#include "PanelWidgets.h"

#include <gtest/gtest.h>

#include "HeadlessImGui.h"

namespace landsite::app {
namespace {

TEST(PanelWidgets, ColoursConvertComponentForComponent) {
    const ImVec4 c = toImVec4(Rgba{0.1f, 0.2f, 0.3f, 0.4f});
    EXPECT_FLOAT_EQ(c.x, 0.1f);
    EXPECT_FLOAT_EQ(c.y, 0.2f);
    EXPECT_FLOAT_EQ(c.z, 0.3f);
    EXPECT_FLOAT_EQ(c.w, 0.4f);
}

TEST(PanelWidgets, ARowLabelPutsTheWidgetAtAFixedColumnFillingTheRow) {
    test::HeadlessImGui imgui;
    float font = 0, cursor_x = 0, item_width = 0, content_right = 0, first_x = 0, start_y = 0, gap_y = 0,
          spacing_y = 0;
    imgui.frame([&] {
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(400, 300));
        ImGui::Begin("rows");
        first_x = ImGui::GetCursorPosX();
        rowLabel("Max slope");
        font = ImGui::GetFontSize();
        cursor_x = ImGui::GetCursorPosX();
        item_width = ImGui::CalcItemWidth();
        content_right = ImGui::GetWindowContentRegionMax().x;
        ImGui::NewLine();
        start_y = ImGui::GetCursorPosY();
        sectionGap();
        gap_y = ImGui::GetCursorPosY();
        spacing_y = ImGui::GetStyle().ItemSpacing.y;
        ImGui::End();
    });
    EXPECT_FLOAT_EQ(cursor_x, font * 8.5f);  // the same column whatever the label's length
    EXPECT_GT(cursor_x, first_x);
    EXPECT_NEAR(item_width, content_right - cursor_x, 1.5f);  // the widget fills the rest
    EXPECT_FLOAT_EQ(gap_y - start_y, spacing_y);
}

TEST(PanelWidgets, AHelpMarkerShowsItsTooltipWhileTheItemIsHovered) {
    test::HeadlessImGui imgui;
    ImVec2 centre;
    const auto draw = [&] {
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::Begin("help");
        ImGui::Button("a button");
        centre = ImVec2((ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) / 2,
                        (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) / 2);
        helpMarker("why");
        ImGui::End();
    };
    ImGui::GetIO().MousePos = ImVec2(-100, -100);
    imgui.frame(draw);
    EXPECT_EQ(test::HeadlessImGui::drawnWindow("##Tooltip_00"), nullptr);
    ImGui::GetIO().MousePos = centre;
    imgui.frame(draw);  // ImGui finds the hovered window at the next frame's start
    imgui.frame(draw);
    EXPECT_NE(test::HeadlessImGui::drawnWindow("##Tooltip_00"), nullptr);
}

TEST(PanelWidgets, TextThatFitsIsKeptWhole) {
    test::HeadlessImGui imgui;
    imgui.frame([] {
        const std::string path = "/home/op/scenes";
        EXPECT_EQ(elideFront(path, ImGui::CalcTextSize(path.c_str()).x), path);
    });
}

TEST(PanelWidgets, TextTooWideKeepsTheLongestEndThatFitsBehindAnEllipsis) {
    test::HeadlessImGui imgui;
    imgui.frame([] {
        const std::string path = "/srv/ci/checkout/build/tests/app/scenes";
        const float max_width = ImGui::CalcTextSize("...build/tests/app/scenes").x + 1.0f;
        const std::string shown = elideFront(path, max_width);
        EXPECT_EQ(shown, "...build/tests/app/scenes");
        EXPECT_LE(ImGui::CalcTextSize(shown.c_str()).x, max_width);
    });
}

TEST(PanelWidgets, EllipsisNeverCutsACharacterInTwo) {
    test::HeadlessImGui imgui;
    imgui.frame([] {
        const std::string path = "/data/\xc3\xa9t\xc3\xa9/\xc3\xa9t\xc3\xa9";  // été/été
        for (float width = 0; width < ImGui::CalcTextSize(path.c_str()).x; width += 1.0f) {
            const std::string shown = elideFront(path, width);
            ASSERT_EQ(shown.rfind("...", 0), 0u) << width;
            ASSERT_NE(static_cast<unsigned char>(shown[3]) & 0xC0, 0x80) << "starts inside a character at " << width;
        }
    });
}

}  // namespace
}  // namespace landsite::app
