#pragma once
// The viewer's window: GLFW, an OpenGL 3.3 core context, the Renderer for the scene and a Dear
// ImGui side panel. Table 1's keys and mouse (app/InputMap), clicks pick cells, files dropped on
// the window open, loading and analysis run off the render thread (app/ViewerSession).
#include <string>

#include "landsite/app/ViewerOptions.h"

namespace landsite::app {

// Why no window can open here ("no display: DISPLAY and WAYLAND_DISPLAY are not set"), or an empty
// string when a display is named.
std::string missingDisplayReason();

// Opens the window and runs until it is closed (or options.exit_after_frames have been drawn).
// Throws Error when there is no display, GLFW cannot start or the context cannot be made; the
// message says so and points to `landsite render`, which needs no display.
void runViewer(const ViewerOptions& options);

}  // namespace landsite::app
