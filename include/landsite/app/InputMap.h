#pragma once
// Table 1 of the thesis as pure functions: a key or a mouse motion goes in, the ViewState changes,
// and anything that is not view state (open a file, save, capture, screenshot, quit) comes back as
// an AppCommand for the window to carry out. No GLFW calls here, so tests drive it without a window;
// key and modifier numbers are GLFW's (GLFW_KEY_*, GLFW_MOD_*), which are plain constants.
#include <span>

#include "landsite/render/ImageView.h"
#include "landsite/render/ViewState.h"

namespace landsite {
struct GridAnalysis;
}

namespace landsite::app {

// What a key means. One value per row of Table 1, plus the keys a CloudCompare or Open3D user looks
// for (point size, help, screenshot, quit).
enum class ViewAction {
    None,
    View2D,          // 2
    View3D,          // 3
    ToggleOverlay,   // 5
    TogglePlanes,    // B
    ToggleProjection,  // P
    ColorSlope,      // F1
    ColorNeighbor,   // F2
    ColorThreshold,  // F3
    ColorKurtosis,   // F4
    ColorTopPicks,   // F5
    ColorElevation,  // F6
    ColorPSafe,      // F7
    ColorUnseen,     // F8
    ToggleSticky,    // T
    SelectSafe,      // M
    MoveLeft,        // left arrow: points move -x
    MoveRight,       // right arrow: +x
    MoveUp,          // up arrow: -y (the camera frame's y points down the image)
    MoveDown,        // down arrow: +y
    MoveNearer,      // X: -z
    MoveFarther,     // Z: +z
    YawPlus,         // A
    YawMinus,        // D
    PitchPlus,       // W
    PitchMinus,      // S
    RollPlus,        // Q
    RollMinus,       // E
    ResetView,       // 0: the home pose
    PointSizeUp,     // + (= or keypad +)
    PointSizeDown,   // - (or keypad -)
    ToggleHelp,      // H
    ToggleColorBar,  // G: the legend over the view
    Screenshot,      // F12 or K
    Open,            // I
    Save,            // O
    Capture,         // C
    ToggleLive,      // L: continuous capture
    TogglePanel,     // Tab
    Quit,            // Esc
};

const char* toString(ViewAction action);

// The key a GLFW key event means, or None. Modifiers do not change the meaning of a key, except
// that Ctrl or Alt with a key is never one of ours (left to the system and to ImGui).
ViewAction actionForKey(int glfw_key, int glfw_mods);

// True for the keys that move the camera, which keep moving while held (as the thesis's keys did
// on every frame); every other action happens once per press.
bool isNavigation(ViewAction action);

// What the window must do after an action; the ViewState part is already done.
enum class AppCommand { None, Open, Save, Capture, ToggleLive, Screenshot, TogglePanel, Quit };

// How far one step of each kind of motion goes. The defaults are the thesis's (0.3 per key frame,
// 3 degrees, 1/500 per pixel of right drag, 1/2 degree per pixel of left drag, 120/150 per wheel
// notch); forView() scales them to the scene on screen.
struct NavigationSteps {
    float translate = 0.3f;           // arrows, Z/X, per press (metres)
    float rotate_deg = 3.0f;          // A/D, W/S, Q/E, per press
    float drag_translate_per_px = 0.002f;  // right drag
    float drag_rotate_deg_per_px = 0.5f;   // left drag
    float wheel_translate = 0.8f;     // one wheel notch
    float held_steps_per_second = 20.0f;   // a held navigation key repeats at this rate

    // Steps for a scene `distance` metres in front of the eye, seen through a vertical field of
    // view `fov_deg` in a viewport `viewport_height_px` tall: a right drag moves the points under the
    // cursor with it, a key press moves 5% of the distance, a wheel notch 10%.
    static NavigationSteps forView(float distance, float fov_deg, int viewport_height_px);
};

// Applies a key action to the view. `analysis` is what M selects from (may be null: no scene yet,
// M then does nothing). Returns what the window has left to do.
AppCommand applyAction(ViewState& view, ViewAction action, const NavigationSteps& steps,
                       const GridAnalysis* analysis);

// Moves the camera for a held navigation key, `seconds` after the last frame: the rate of
// held_steps_per_second steps of that action. Does nothing for a non-navigation action.
void applyHeld(ViewState& view, ViewAction action, const NavigationSteps& steps, double seconds);

enum class MouseButton { Left, Right, Middle };

// A drag of (dx, dy) pixels (x right, y down) with `button` held.
//   2D: the left or right button pans the image (ViewState::image), in the units of `image_fitted`,
//       the image's rectangle at zoom 1 (Renderer::imageRect); the camera stays.
//   3D, as the thesis's WM_MOUSEMOVE: left: pitch and yaw; shift + left: pitch and roll;
//       right: x and y translation; shift + right: x and z translation.
// The middle button does nothing in either (its wheel is applyWheel).
void applyDrag(ViewState& view, MouseButton button, bool shift, double dx_px, double dy_px,
               const NavigationSteps& steps, const ImageRect& image_fitted);

// Where the pointer is over the 2D view: the cursor and the image's rectangle at zoom 1
// (Renderer::imageRect), in the same units and origin.
struct ImagePointer {
    float x = 0, y = 0;
    ImageRect fitted;
};

// The wheel, `notches` up (away from the user):
//   2D: zooms in by kImageZoomPerNotch a notch about the pointer, so that the image point under the
//       cursor stays under it; the camera stays.
//   3D: brings the points nearer (-z), as the thesis's Camera.z -= delta / 150.
void applyWheel(ViewState& view, double notches, const NavigationSteps& steps, const ImagePointer& pointer);

// The reference the panel, the help overlay (H) and docs/viewer.md show: Table 1's rows in its
// order, then the viewer's own keys and mouse.
struct KeyBinding {
    const char* input;   // "F3", "Shift + right drag"
    const char* effect;  // "Colour cells by verdict (safe blue, unsafe vermilion)"
    bool from_table1;    // a row of the thesis's Table 1
};
std::span<const KeyBinding> keyBindings();

}  // namespace landsite::app
