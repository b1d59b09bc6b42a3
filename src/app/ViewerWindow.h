#pragma once
// The viewer's window (private to app): GLFW's window and OpenGL context, Dear ImGui, the
// Renderer and the session. ViewerWindow.cpp opens it, draws its frames, takes screenshots and
// writes the state report; ViewerInput.cpp turns GLFW's keys, mouse, drops and focus into
// changes of the view and the session.
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "OffscreenTarget.h"
#include "PanelLayer.h"
#include "ViewerPanel.h"
#include "landsite/app/InputMap.h"
#include "landsite/app/ViewerOptions.h"
#include "landsite/app/ViewerSession.h"
#include "landsite/render/Renderer.h"

namespace landsite::app {

inline constexpr const char* kNoWindowHint = "`landsite render` draws the same view to a PNG without one";
// Frames drawn after the last event, so that ImGui's hover and release states settle.
inline constexpr int kSettleFrames = 3;

// glfwInit and glfwTerminate as a scope, so that every exit path terminates GLFW.
struct GlfwLibrary {
    GlfwLibrary();
    ~GlfwLibrary() { glfwTerminate(); }
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

struct WindowDeleter {
    void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};

struct ImGuiScope;

class ViewerWindow {
public:
    explicit ViewerWindow(const ViewerOptions& options);
    ~ViewerWindow();
    void run();

private:
    using Clock = std::chrono::steady_clock;

    // Where the view is: right of the panel, in window coordinates (cursor units) and in
    // framebuffer pixels (which differ on a HiDPI screen).
    struct Layout {
        int window_w = 1, window_h = 1, fb_w = 1, fb_h = 1;
        float scale_x = 1, scale_y = 1;  // framebuffer pixels per window unit
        float view_x = 0, view_w = 1;    // window units
        int view_px_x = 0, view_px_w = 1, view_px_h = 1;
    };
    Layout layout() const;
    bool insideView(double x, double y) const;
    NavigationSteps steps() const;
    // The 2D view's image at zoom 1 in cursor units (window units, origin the window's top left),
    // what the wheel zooms about and a drag pans: the cursor's units cancel out of ImageView.
    ImageRect fittedImage() const;

    static ViewerWindow& self(GLFWwindow* window) {
        return *static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
    }
    void setCallbacks();
    void onKey(int key, int action, int mods);
    // Before and after ImGui::NewFrame: the keys tapped since the last frame down for that frame.
    void latchTappedKeys();
    void releaseTappedKeys();
    void onMouseButton(int button, int action, int mods);
    void onCursor(double x, double y);
    void onScroll(double dy);
    void onDrop(int count, const char** paths);
    void onFocus(bool focused);

    void runCommand(AppCommand command);
    void applyPointBudget(const ViewerOptions& options);
    void click(double x, double y);
    void applyHeldKeys(double seconds);
    void drawFrame();
    void saveScreenshot(const Layout& l);
    void updateTitle();
    void writeReport() const;
    bool busy() const;

    ViewerOptions options_;
    GlfwLibrary glfw_;
    std::unique_ptr<GLFWwindow, WindowDeleter> window_;
    std::unique_ptr<ImGuiScope> imgui_;
    std::unique_ptr<Renderer> renderer_;
    OffscreenTarget target_;
    PanelLayer panel_layer_;
    ViewerSession session_;
    PanelState panel_;

    struct HeldKey {
        ViewAction action;
        Clock::time_point since;
    };
    std::map<int, HeldKey> held_;  // GLFW key -> the navigation it does
    struct Drag {
        bool active = false;
        bool dragging = false;  // past the threshold: moving the camera, not a click
        MouseButton button = MouseButton::Left;
        double start_x = 0, start_y = 0, last_x = 0, last_y = 0;
    } drag_;

    bool screenshot_requested_ = false;
    bool swallow_chars_ = false;
    // Keys pressed since the last frame. ImGui 1.86 reads a key as down or not once a frame, so a
    // quick tap (down and up between two frames: Return in the path field) would never reach it;
    // each is shown to it as down for one frame (latchTappedKeys).
    std::vector<int> tapped_keys_;
    bool modifiers_stale_ = false;  // a tapped key went back up: Ctrl, Shift... follow at the next frame
    std::vector<std::string> screenshots_;
    std::vector<std::string> saved_;
    std::string title_;
    int settle_frames_ = kSettleFrames;
    long frames_ = 0;           // drawn since the window opened
    long counted_frames_ = 0;   // drawn since the first load finished (for exit_after_frames)
    double frame_ms_ = 0;       // smoothed CPU time per frame
    double fps_ = 0;
    std::vector<double> frame_intervals_ms_;  // each frame's time since the last, once loaded
    Clock::time_point last_frame_ = Clock::now();
    std::string last_status_text_;  // what the status bar showed in the last frame
    FrameStats shown_stats_;  // what the panel's timing shows, renewed twice a second
    Clock::time_point stats_shown_at_{};
};

}  // namespace landsite::app
