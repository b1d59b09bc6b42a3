#include "ViewerInput.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "ViewerWindow.h"
#include "landsite/app/Selection.h"

namespace landsite::app {

MouseButton mouseButtonFor(int glfw_button) {
    return glfw_button == GLFW_MOUSE_BUTTON_LEFT    ? MouseButton::Left
           : glfw_button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                    : MouseButton::Middle;
}

bool isPastDragThreshold(double start_x, double start_y, double x, double y) {
    return std::hypot(x - start_x, y - start_y) >= kDragThresholdPx;
}

bool isRepeating(double held_seconds) { return held_seconds > kHeldDelaySeconds; }

std::string dropNote(int count) {
    if (count <= 1) return {};
    return "opening the first of the " + std::to_string(count) + " files dropped";
}

void ViewerWindow::setCallbacks() {
    GLFWwindow* w = window_.get();
    glfwSetWindowUserPointer(w, this);
    glfwSetKeyCallback(w, [](GLFWwindow* w, int key, int, int action, int mods) {
        self(w).onKey(key, action, mods);
    });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* w, int button, int action, int mods) {
        self(w).onMouseButton(button, action, mods);
    });
    glfwSetCursorPosCallback(w, [](GLFWwindow* w, double x, double y) { self(w).onCursor(x, y); });
    glfwSetScrollCallback(w, [](GLFWwindow* w, double, double dy) { self(w).onScroll(dy); });
    glfwSetDropCallback(w, [](GLFWwindow* w, int count, const char** paths) { self(w).onDrop(count, paths); });
    glfwSetWindowFocusCallback(w, [](GLFWwindow* w, int focused) { self(w).onFocus(focused != 0); });
    glfwSetWindowRefreshCallback(w, [](GLFWwindow* w) { self(w).settle_frames_ = kSettleFrames; });
}

bool ViewerWindow::insideView(double x, double y) const {
    const Layout l = layout();
    return x >= l.view_x && x < l.window_w && y >= 0 && y < l.window_h;
}

ImageRect ViewerWindow::fittedImage() const {
    const Layout l = layout();
    const ImageRect r = renderer_->imageRect(l.view_px_w, l.view_px_h);
    return {l.view_x + r.x / l.scale_x, r.y / l.scale_y, r.width / l.scale_x, r.height / l.scale_y};
}

NavigationSteps ViewerWindow::steps() const {
    const ViewState& view = session_.view();
    // The pivot is camera.z in front of the eye; never let the steps shrink to nothing near it.
    const float distance = std::max(view.camera.z, 0.02f * std::max(view.home.z, 0.1f));
    return NavigationSteps::forView(distance, view.camera.fov_deg, layout().window_h);
}

void ViewerWindow::onKey(int key, int action, int mods) {
    settle_frames_ = kSettleFrames;
    if (action == GLFW_PRESS && key >= 0 && key < static_cast<int>(IM_ARRAYSIZE(ImGuiIO::KeysDown)))
        tapped_keys_.push_back(key);
    if (action == GLFW_RELEASE) {
        held_.erase(key);
        return;
    }
    if (action != GLFW_PRESS) return;  // a key acts once per press; the OS's repeats are ignored
    if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing in the panel
    const ViewAction a = actionForKey(key, mods);
    if (a == ViewAction::None) return;
    if (isNavigation(a)) held_[key] = {a, Clock::now()};
    runCommand(applyAction(session_.view(), a, steps(), session_.analysis()));
}

namespace {

// ImGui 1.86's backend sets the modifiers from the keys in its key callback; the latch changes
// the keys after it, so the modifiers follow them again.
void modifiersFromKeys(ImGuiIO& io) {
    const auto down = [&](int a, int b) { return io.KeysDown[a] || io.KeysDown[b]; };
    io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
    io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
}

}  // namespace

void ViewerWindow::latchTappedKeys() {
    ImGuiIO& io = ImGui::GetIO();
    if (tapped_keys_.empty() && !modifiers_stale_) return;
    for (const int key : tapped_keys_) io.KeysDown[key] = true;
    modifiersFromKeys(io);
    modifiers_stale_ = false;
}

void ViewerWindow::releaseTappedKeys() {
    // Back to what the keyboard holds now, so that the next frame sees a tapped key's release.
    ImGuiIO& io = ImGui::GetIO();
    if (tapped_keys_.empty()) return;
    for (const int key : tapped_keys_) io.KeysDown[key] = glfwGetKey(window_.get(), key) == GLFW_PRESS;
    // The modifiers follow before the next NewFrame, not now: within a frame ImGui holds them
    // equal to the KeyMods it took at NewFrame (a Ctrl tapped with a click on a slider, changed
    // here, tripped its assertion and ended the viewer).
    modifiers_stale_ = true;
    tapped_keys_.clear();
}

void ViewerWindow::runCommand(AppCommand command) {
    switch (command) {
        case AppCommand::None: break;
        case AppCommand::Open:
            panel_.visible = true;
            panel_.focus_file = true;
            swallow_chars_ = true;  // the 'i' itself must not land in the field it focuses
            break;
        case AppCommand::Save:
            if (auto path = session_.save()) saved_.push_back(path->string());
            break;
        case AppCommand::Capture: session_.capture(); break;
        case AppCommand::ToggleLive: session_.setLive(!session_.live()); break;
        case AppCommand::Screenshot: screenshot_requested_ = true; break;
        case AppCommand::TogglePanel: panel_.visible = !panel_.visible; break;
        case AppCommand::Quit: glfwSetWindowShouldClose(window_.get(), GLFW_TRUE); break;
    }
}

void ViewerWindow::onMouseButton(int button, int action, int mods) {
    settle_frames_ = kSettleFrames;
    double x = 0, y = 0;
    glfwGetCursorPos(window_.get(), &x, &y);
    const MouseButton which = mouseButtonFor(button);
    if (action == GLFW_PRESS) {
        if (drag_.active || which == MouseButton::Middle) return;  // one button at a time
        if (ImGui::GetIO().WantCaptureMouse || !insideView(x, y)) return;
        drag_ = Drag{true, false, which, x, y, x, y};
    } else if (action == GLFW_RELEASE && drag_.active && drag_.button == which) {
        if (!drag_.dragging && which == MouseButton::Left) click(x, y);
        drag_.active = false;
    }
}

void ViewerWindow::onCursor(double x, double y) {
    if (!drag_.active) return;
    settle_frames_ = kSettleFrames;
    if (!drag_.dragging) {
        if (!isPastDragThreshold(drag_.start_x, drag_.start_y, x, y)) return;
        drag_.dragging = true;
    }
    GLFWwindow* w = window_.get();
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    applyDrag(session_.view(), drag_.button, shift, x - drag_.last_x, y - drag_.last_y, steps(), fittedImage());
    drag_.last_x = x;
    drag_.last_y = y;
}

void ViewerWindow::onScroll(double dy) {
    settle_frames_ = kSettleFrames;
    double x = 0, y = 0;
    glfwGetCursorPos(window_.get(), &x, &y);
    if (ImGui::GetIO().WantCaptureMouse || !insideView(x, y)) return;
    applyWheel(session_.view(), dy, steps(),
               ImagePointer{static_cast<float>(x), static_cast<float>(y), fittedImage()});
}

void ViewerWindow::onDrop(int count, const char** paths) {
    settle_frames_ = kSettleFrames;
    if (count < 1) return;
    panel_.path = paths[0];
    session_.open(paths[0]);
    if (const std::string note = dropNote(count); !note.empty()) session_.say(note);
}

void ViewerWindow::onFocus(bool focused) {
    settle_frames_ = kSettleFrames;
    if (!focused) {
        // The releases go to another window: forget what was held, or it would keep moving.
        held_.clear();
        drag_.active = false;
    }
}

void ViewerWindow::click(double x, double y) {
    if (!session_.analysis() || !renderer_->hasScene()) return;
    const Layout l = layout();
    const int px = static_cast<int>((x - l.view_x) * l.scale_x);
    const int py = static_cast<int>(y * l.scale_y);
    clickCell(session_.view(), renderer_->pick(session_.view(), l.view_px_w, l.view_px_h, px, py));
}

void ViewerWindow::applyHeldKeys(double seconds) {
    const auto now = Clock::now();
    const NavigationSteps s = steps();
    for (const auto& [key, held] : held_)
        if (isRepeating(std::chrono::duration<double>(now - held.since).count()))
            applyHeld(session_.view(), held.action, s, seconds);
}

}  // namespace landsite::app
