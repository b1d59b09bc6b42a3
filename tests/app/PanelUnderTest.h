#pragma once
// What a test of the panel draws with: a headless ImGui context, a session with nothing open
// (saving into a folder of its own), the panel's state and what a frame requests of the window.
#include "HeadlessImGui.h"
#include "ViewerPanel.h"
#include "common/TempFolder.h"

namespace landsite::test {

struct PanelUnderTest {
    explicit PanelUnderTest(const AnalysisOptions& options = {}) : session(options, out.path()) {}
    HeadlessImGui imgui;
    TempFolder out;
    app::ViewerSession session;
    app::PanelState panel;
    app::PanelRequests requests;
};

}  // namespace landsite::test
