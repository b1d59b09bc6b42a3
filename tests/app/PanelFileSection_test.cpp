// The File section: its listing of the browser's folder (refreshed when the folder changes or
// every 3 s), the browser's labels, the live line, and the section in a headless ImGui frame.
#include "PanelFileSection.h"

#include <fstream>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "PanelUnderTest.h"

namespace landsite::app {
namespace {

using std::chrono::seconds;
using std::chrono::steady_clock;

TEST(PanelFileSection, TheListingIsTakenAgainWhenTheFolderChangesOrIsThreeSecondsOld) {
    test::TempFolder folder;
    std::filesystem::create_directory(folder / "scenes");
    std::ofstream(folder / "a.ppm") << "P6";
    std::ofstream(folder / "notes.txt") << "not a scene";
    PanelState panel;
    panel.folder = folder.path();
    const auto start = steady_clock::now();
    refreshListing(panel, start);
    ASSERT_EQ(panel.entries.size(), 2u);  // listFolder's data sets: the .txt is left out
    EXPECT_EQ(panel.entries[0].name, "scenes");
    EXPECT_EQ(panel.entries[1].name, "a.ppm");
    EXPECT_EQ(panel.listed, folder.path());

    std::ofstream(folder / "b.ppm") << "P6";
    refreshListing(panel, start + seconds(2));
    EXPECT_EQ(panel.entries.size(), 2u) << "listed again before 3 s";
    refreshListing(panel, start + seconds(3));
    ASSERT_EQ(panel.entries.size(), 3u);
    EXPECT_EQ(panel.entries[2].name, "b.ppm");

    panel.folder = folder / "scenes";
    refreshListing(panel, start + seconds(3));
    EXPECT_TRUE(panel.entries.empty()) << "a new folder is listed at once";
    EXPECT_EQ(panel.listed, folder / "scenes");
}

TEST(PanelFileSection, AFolderThatCannotBeListedLeavesItsReasonAndNoEntries) {
    test::TempFolder folder;
    std::ofstream(folder / "a.ppm") << "P6";
    PanelState panel;
    panel.folder = folder.path();
    refreshListing(panel, steady_clock::now());
    ASSERT_EQ(panel.entries.size(), 1u);
    panel.folder = folder / "gone";
    refreshListing(panel, steady_clock::now());
    EXPECT_TRUE(panel.entries.empty());
    EXPECT_NE(panel.folder_error.find("gone"), std::string::npos) << panel.folder_error;
    panel.folder = folder.path();
    refreshListing(panel, steady_clock::now());
    EXPECT_TRUE(panel.folder_error.empty()) << "the reason goes with the next listing";
}

TEST(PanelFileSection, AFoldersLabelEndsInASlash) {
    EXPECT_EQ(browserLabel(FolderEntry{"scenes", true, 0}), "scenes/");
    EXPECT_EQ(browserLabel(FolderEntry{"ramp.ppm", false, 812}), "ramp.ppm");
}

TEST(PanelFileSection, TheLiveLineAddsTheStereoStages) {
    CaptureTimes t;
    t.capture_ms = 12.4;
    t.rectify_ms = 10;
    t.match_ms = 25;
    t.reproject_ms = 5.2;
    t.analyse_ms = 8;
    EXPECT_EQ(liveCaptureLine(2.54, t),
              "live 2.5 frames/s; last frame: capture 12, stereo 40, analyse 8 ms (Timing)");
}

// Issue 10: the Live checkbox stood beside Save and Capture, past the panel's right edge, unseen.
// No item of the section may reach past the edge of the narrowest panel.
// The browser's folder line too, in a folder as deep as a build tree on a CI machine.
TEST(PanelFileSection, EveryItemFitsInTheNarrowestPanel) {
    test::PanelUnderTest ui;
    test::TempFolder folder;
    ui.panel.folder = folder / "a-rather-long-folder-name" / "and-another-one-below-it" / "scenes";
    std::filesystem::create_directories(ui.panel.folder);
    float reached = 0, edge = 0;
    ui.imgui.frame([&] {
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(kPanelMinWidth, 700));
        ImGui::Begin("panel");
        drawFileSection(ui.session, ui.panel, ui.requests);
        reached = ImGui::GetCurrentWindow()->DC.CursorMaxPos.x;  // the right edge of the widest item
        edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
        ImGui::End();
    });
    EXPECT_GT(reached, 0.0f);
    EXPECT_LE(reached, edge + 0.5f) << "an item ends past the panel's edge";
}

TEST(PanelFileSection, KeyIsFocusIsTakenAndTheBrowserStartsInTheWorkingFolder) {
    test::PanelUnderTest ui;
    ui.panel.focus_file = true;
    ui.imgui.frameInWindow([&] { drawFileSection(ui.session, ui.panel, ui.requests); });
    EXPECT_FALSE(ui.panel.focus_file);
    EXPECT_EQ(ui.panel.folder, std::filesystem::current_path());
    EXPECT_EQ(ui.panel.listed, std::filesystem::current_path());
    EXPECT_FALSE(ui.requests.capture);
    EXPECT_FALSE(ui.requests.screenshot);
}

}  // namespace
}  // namespace landsite::app
