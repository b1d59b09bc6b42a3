#include "landsite/app/InputMap.h"

#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>

#include "landsite/app/Selection.h"
#include "landsite/core/Units.h"

namespace landsite::app {

namespace {

constexpr float kMinPointSize = 1.0f;
constexpr float kMaxPointSize = 16.0f;

// The camera change of one step of a navigation action, scaled by `amount` steps.
void move(CameraPose& camera, ViewAction action, const NavigationSteps& steps, float amount) {
    const float t = steps.translate * amount;
    const float r = steps.rotate_deg * amount;
    switch (action) {
        case ViewAction::MoveLeft: camera.x -= t; break;
        case ViewAction::MoveRight: camera.x += t; break;
        case ViewAction::MoveUp: camera.y -= t; break;
        case ViewAction::MoveDown: camera.y += t; break;
        case ViewAction::MoveNearer: camera.z -= t; break;
        case ViewAction::MoveFarther: camera.z += t; break;
        case ViewAction::YawPlus: camera.yaw += r; break;
        case ViewAction::YawMinus: camera.yaw -= r; break;
        case ViewAction::PitchPlus: camera.pitch += r; break;
        case ViewAction::PitchMinus: camera.pitch -= r; break;
        case ViewAction::RollPlus: camera.roll += r; break;
        case ViewAction::RollMinus: camera.roll -= r; break;
        default: break;
    }
}

}  // namespace

const char* toString(ViewAction action) {
    switch (action) {
        case ViewAction::None: return "none";
        case ViewAction::View2D: return "view_2d";
        case ViewAction::View3D: return "view_3d";
        case ViewAction::ToggleOverlay: return "toggle_overlay";
        case ViewAction::TogglePlanes: return "toggle_planes";
        case ViewAction::ToggleProjection: return "toggle_projection";
        case ViewAction::ColorSlope: return "color_slope";
        case ViewAction::ColorNeighbor: return "color_neighbor";
        case ViewAction::ColorThreshold: return "color_threshold";
        case ViewAction::ColorKurtosis: return "color_kurtosis";
        case ViewAction::ColorTopPicks: return "color_top_picks";
        case ViewAction::ColorElevation: return "color_elevation";
        case ViewAction::ColorPSafe: return "color_p_safe";
        case ViewAction::ColorUnseen: return "color_unseen";
        case ViewAction::ToggleSticky: return "toggle_sticky";
        case ViewAction::SelectSafe: return "select_safe";
        case ViewAction::MoveLeft: return "move_left";
        case ViewAction::MoveRight: return "move_right";
        case ViewAction::MoveUp: return "move_up";
        case ViewAction::MoveDown: return "move_down";
        case ViewAction::MoveNearer: return "move_nearer";
        case ViewAction::MoveFarther: return "move_farther";
        case ViewAction::YawPlus: return "yaw_plus";
        case ViewAction::YawMinus: return "yaw_minus";
        case ViewAction::PitchPlus: return "pitch_plus";
        case ViewAction::PitchMinus: return "pitch_minus";
        case ViewAction::RollPlus: return "roll_plus";
        case ViewAction::RollMinus: return "roll_minus";
        case ViewAction::ResetView: return "reset_view";
        case ViewAction::PointSizeUp: return "point_size_up";
        case ViewAction::PointSizeDown: return "point_size_down";
        case ViewAction::ToggleHelp: return "toggle_help";
        case ViewAction::ToggleColorBar: return "toggle_color_bar";
        case ViewAction::Screenshot: return "screenshot";
        case ViewAction::Open: return "open";
        case ViewAction::Save: return "save";
        case ViewAction::Capture: return "capture";
        case ViewAction::ToggleLive: return "toggle_live";
        case ViewAction::TogglePanel: return "toggle_panel";
        case ViewAction::Quit: return "quit";
    }
    return "none";
}

ViewAction actionForKey(int key, int mods) {
    if (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) return ViewAction::None;
    switch (key) {
        case GLFW_KEY_2: case GLFW_KEY_KP_2: return ViewAction::View2D;
        case GLFW_KEY_3: case GLFW_KEY_KP_3: return ViewAction::View3D;
        case GLFW_KEY_5: case GLFW_KEY_KP_5: return ViewAction::ToggleOverlay;
        case GLFW_KEY_0: case GLFW_KEY_KP_0: return ViewAction::ResetView;
        case GLFW_KEY_B: return ViewAction::TogglePlanes;
        case GLFW_KEY_P: return ViewAction::ToggleProjection;
        case GLFW_KEY_F1: return ViewAction::ColorSlope;
        case GLFW_KEY_F2: return ViewAction::ColorNeighbor;
        case GLFW_KEY_F3: return ViewAction::ColorThreshold;
        case GLFW_KEY_F4: return ViewAction::ColorKurtosis;
        case GLFW_KEY_F5: return ViewAction::ColorTopPicks;
        case GLFW_KEY_F6: return ViewAction::ColorElevation;
        case GLFW_KEY_F7: return ViewAction::ColorPSafe;
        case GLFW_KEY_F8: return ViewAction::ColorUnseen;
        case GLFW_KEY_T: return ViewAction::ToggleSticky;
        case GLFW_KEY_M: return ViewAction::SelectSafe;
        case GLFW_KEY_LEFT: return ViewAction::MoveLeft;
        case GLFW_KEY_RIGHT: return ViewAction::MoveRight;
        case GLFW_KEY_UP: return ViewAction::MoveUp;
        case GLFW_KEY_DOWN: return ViewAction::MoveDown;
        case GLFW_KEY_Z: return ViewAction::MoveFarther;
        case GLFW_KEY_X: return ViewAction::MoveNearer;
        case GLFW_KEY_A: return ViewAction::YawPlus;
        case GLFW_KEY_D: return ViewAction::YawMinus;
        case GLFW_KEY_W: return ViewAction::PitchPlus;
        case GLFW_KEY_S: return ViewAction::PitchMinus;
        case GLFW_KEY_Q: return ViewAction::RollPlus;
        case GLFW_KEY_E: return ViewAction::RollMinus;
        case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: return ViewAction::PointSizeUp;
        case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: return ViewAction::PointSizeDown;
        case GLFW_KEY_H: return ViewAction::ToggleHelp;
        case GLFW_KEY_G: return ViewAction::ToggleColorBar;
        case GLFW_KEY_F12: case GLFW_KEY_K: return ViewAction::Screenshot;
        case GLFW_KEY_I: return ViewAction::Open;
        case GLFW_KEY_O: return ViewAction::Save;
        case GLFW_KEY_C: return ViewAction::Capture;
        case GLFW_KEY_L: return ViewAction::ToggleLive;
        case GLFW_KEY_TAB: return ViewAction::TogglePanel;
        case GLFW_KEY_ESCAPE: return ViewAction::Quit;
        default: return ViewAction::None;
    }
}

bool isNavigation(ViewAction action) {
    switch (action) {
        case ViewAction::MoveLeft: case ViewAction::MoveRight: case ViewAction::MoveUp:
        case ViewAction::MoveDown: case ViewAction::MoveNearer: case ViewAction::MoveFarther:
        case ViewAction::YawPlus: case ViewAction::YawMinus: case ViewAction::PitchPlus:
        case ViewAction::PitchMinus: case ViewAction::RollPlus: case ViewAction::RollMinus:
            return true;
        default:
            return false;
    }
}

NavigationSteps NavigationSteps::forView(float distance, float fov_deg, int viewport_height_px) {
    NavigationSteps steps;
    const float d = std::max(distance, 1e-3f);
    steps.translate = 0.05f * d;
    steps.wheel_translate = 0.1f * d;
    const float visible_height = 2.0f * d * static_cast<float>(std::tan(radians(0.5 * fov_deg)));
    steps.drag_translate_per_px = visible_height / static_cast<float>(std::max(viewport_height_px, 1));
    return steps;
}

AppCommand applyAction(ViewState& view, ViewAction action, const NavigationSteps& steps,
                       const GridAnalysis* analysis) {
    if (isNavigation(action)) {
        move(view.camera, action, steps, 1.0f);
        return AppCommand::None;
    }
    switch (action) {
        case ViewAction::View2D: view.mode = ViewMode::View2D; break;
        case ViewAction::View3D: view.mode = ViewMode::View3D; break;
        case ViewAction::ToggleOverlay: view.overlay3d = !view.overlay3d; break;
        case ViewAction::TogglePlanes: view.show_planes = !view.show_planes; break;
        case ViewAction::ToggleProjection: view.camera.perspective = !view.camera.perspective; break;
        case ViewAction::ColorSlope: view.color = ColorMode::Slope; break;
        case ViewAction::ColorNeighbor: view.color = ColorMode::Neighbor; break;
        case ViewAction::ColorThreshold: view.color = ColorMode::Threshold; break;
        case ViewAction::ColorKurtosis: view.color = ColorMode::Kurtosis; break;
        case ViewAction::ColorTopPicks: view.color = ColorMode::TopPicks; break;
        case ViewAction::ColorElevation: view.color = ColorMode::Elevation; break;
        case ViewAction::ColorPSafe: view.color = ColorMode::PSafe; break;
        case ViewAction::ColorUnseen: view.color = ColorMode::Unseen; break;
        case ViewAction::ToggleSticky: view.sticky_selection = !view.sticky_selection; break;
        case ViewAction::SelectSafe:
            if (analysis) selectSafeCells(view, *analysis);
            break;
        case ViewAction::ResetView:
            view.camera = view.home;
            view.image = ImageView{};
            break;
        case ViewAction::PointSizeUp:
            view.point_size = std::min(kMaxPointSize, view.point_size + 1.0f);
            break;
        case ViewAction::PointSizeDown:
            view.point_size = std::max(kMinPointSize, view.point_size - 1.0f);
            break;
        case ViewAction::ToggleHelp: view.show_help = !view.show_help; break;
        case ViewAction::ToggleColorBar: view.show_color_bar = !view.show_color_bar; break;
        case ViewAction::Screenshot: return AppCommand::Screenshot;
        case ViewAction::Open: return AppCommand::Open;
        case ViewAction::Save: return AppCommand::Save;
        case ViewAction::Capture: return AppCommand::Capture;
        case ViewAction::ToggleLive: return AppCommand::ToggleLive;
        case ViewAction::TogglePanel: return AppCommand::TogglePanel;
        case ViewAction::Quit: return AppCommand::Quit;
        default: break;
    }
    return AppCommand::None;
}

void applyHeld(ViewState& view, ViewAction action, const NavigationSteps& steps, double seconds) {
    if (!isNavigation(action) || seconds <= 0) return;
    move(view.camera, action, steps, static_cast<float>(seconds * steps.held_steps_per_second));
}

void applyDrag(ViewState& view, MouseButton button, bool shift, double dx_px, double dy_px,
               const NavigationSteps& steps, const ImageRect& image_fitted) {
    const float dx = static_cast<float>(dx_px), dy = static_cast<float>(dy_px);
    if (view.mode == ViewMode::View2D) {
        if (button != MouseButton::Middle) view.image = panImage(view.image, image_fitted, dx, dy);
        return;
    }
    CameraPose& c = view.camera;
    if (button == MouseButton::Left) {
        c.pitch += dy * steps.drag_rotate_deg_per_px;
        if (shift)
            c.roll += dx * steps.drag_rotate_deg_per_px;
        else
            c.yaw -= dx * steps.drag_rotate_deg_per_px;
    } else if (button == MouseButton::Right) {
        c.x += dx * steps.drag_translate_per_px;
        if (shift)
            c.z += dy * steps.drag_translate_per_px;
        else
            c.y += dy * steps.drag_translate_per_px;
    }
}

std::span<const KeyBinding> keyBindings() {
    static constexpr KeyBinding kBindings[] = {
        {"2", "2D view: the camera image with the grid tinted", true},
        {"3", "3D view: the point cloud and the fitted planes", true},
        {"5", "Toggle the 3D overlay: selected cells' points and planes over the 2D view", true},
        {"B", "Hide / show the fitted planes (3D)", true},
        {"I", "Open a data set (the file field and browser in the panel)", true},
        {"C", "Capture a scene from the configured source", true},
        {"O", "Save the scene as <timestamp>.ppm (never overwrites)", true},
        {"M", "Select every safe cell", true},
        {"T", "Toggle sticky selection (clicks add to the selection)", true},
        {"Left / Right", "Move the points along -x / +x", true},
        {"Up / Down", "Move the points up / down (-y / +y)", true},
        {"Z / X", "Move the points along +z / -z (away / nearer)", true},
        {"A / D", "Yaw + / -", true},
        {"W / S", "Pitch + / -", true},
        {"Q / E", "Roll + / -", true},
        {"0", "Reset the view: the 3D camera to the home pose (fitted to the cloud), the 2D image to fit", true},
        {"F1", "Colour cells by slope", true},
        {"F2", "Colour cells by mean angle to the neighbouring planes", true},
        {"F3", "Colour cells by verdict: safe blue, unsafe vermilion, unknown grey", true},
        {"F4", "Colour cells by kurtosis of the residuals", true},
        {"Left drag", "Pitch and yaw (3D); pan the image (2D)", true},
        {"Shift + left drag", "Pitch and roll (3D)", true},
        {"Right drag", "Move along x and y (3D); pan the image (2D)", true},
        {"Shift + right drag", "Move along x and z (3D)", true},
        {"Wheel", "Move along z (3D); zoom the image about the cursor (2D)", true},
        {"L", "Live mode: capture from the source continuously, showing the newest frame", false},
        {"Click", "Select a cell (its figures go in the title bar and the panel)", false},
        {"F5", "Colour the best three landing sites yellow, sky blue and purple (1st, 2nd, 3rd); with none, the place nearest to one, white, and what stops it", false},
        {"F6", "The elevation map: each map cell's height above the ground plane", false},
        {"F7", "The elevation map: the chance a vehicle set down there lands safely (in nines)", false},
        {"F8", "The elevation map: ground it holds no point for (grey) and one-cell gaps filled (green)", false},
        {"P", "Perspective / orthographic projection", false},
        {"+ / -", "Larger / smaller points", false},
        {"H", "Show / hide this help", false},
        {"G", "Show / hide the colour bar (the legend), to see the corner of the view it covers", false},
        {"F12 or K", "Screenshot as landsite-<time>.png (never overwrites)", false},
        {"Tab", "Hide / show the side panel", false},
        {"Drop a file", "Open it", false},
        {"Esc", "Quit", false},
    };
    return kBindings;
}

void applyWheel(ViewState& view, double notches, const NavigationSteps& steps, const ImagePointer& pointer) {
    if (view.mode == ViewMode::View2D) {
        const float factor = std::pow(kImageZoomPerNotch, static_cast<float>(notches));
        view.image = zoomImageAbout(view.image, pointer.fitted, factor, pointer.x, pointer.y);
        return;
    }
    view.camera.z -= static_cast<float>(notches) * steps.wheel_translate;
}

}  // namespace landsite::app
