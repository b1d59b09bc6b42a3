// Every row of Table 1 (and the viewer's own keys) as its effect on a ViewState.
#include "landsite/app/InputMap.h"

#include <regex>
#include <set>
#include <string>

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite::app {
namespace {

NavigationSteps testSteps() {
    NavigationSteps s;
    s.translate = 0.25f;
    s.rotate_deg = 4.0f;
    s.drag_translate_per_px = 0.01f;
    s.drag_rotate_deg_per_px = 0.5f;
    s.wheel_translate = 0.75f;
    s.held_steps_per_second = 10.0f;
    return s;
}

// A view away from every default, so that a change in any direction shows.
ViewState startView() {
    ViewState v;
    v.camera.x = 1.0f;
    v.camera.y = 2.0f;
    v.camera.z = 7.0f;
    v.camera.roll = 10.0f;
    v.camera.pitch = 20.0f;
    v.camera.yaw = 30.0f;
    v.home.z = 5.0f;
    v.home.pivot_z = 5.0f;
    v.point_size = 4.0f;
    return v;
}

// startView() in the 3D view, where the mouse moves the camera as Table 1 says.
ViewState start3D() {
    ViewState v = startView();
    v.mode = ViewMode::View3D;
    return v;
}

// A 400 x 300 image fitted at (100, 50) in the view: what the mouse pans and zooms in 2D.
const ImageRect kFitted{100.0f, 50.0f, 400.0f, 300.0f};

void expectSameImageView(const ImageView& a, const ImageView& b) {
    EXPECT_FLOAT_EQ(a.zoom, b.zoom);
    EXPECT_FLOAT_EQ(a.pan_x, b.pan_x);
    EXPECT_FLOAT_EQ(a.pan_y, b.pan_y);
}

struct Pressed {
    ViewState view;
    AppCommand command;
};

Pressed press(int key, ViewState view = startView(), const GridAnalysis* analysis = nullptr, int mods = 0) {
    const AppCommand command = applyAction(view, actionForKey(key, mods), testSteps(), analysis);
    return {view, command};
}

void expectSameCamera(const CameraPose& a, const CameraPose& b) {
    EXPECT_FLOAT_EQ(a.x, b.x);
    EXPECT_FLOAT_EQ(a.y, b.y);
    EXPECT_FLOAT_EQ(a.z, b.z);
    EXPECT_FLOAT_EQ(a.roll, b.roll);
    EXPECT_FLOAT_EQ(a.pitch, b.pitch);
    EXPECT_FLOAT_EQ(a.yaw, b.yaw);
    EXPECT_EQ(a.perspective, b.perspective);
    EXPECT_FLOAT_EQ(a.pivot_z, b.pivot_z);
}

TEST(InputMap, Key2And3SwitchTheView) {
    ViewState v = startView();
    v.mode = ViewMode::View3D;
    EXPECT_EQ(press(GLFW_KEY_2, v).view.mode, ViewMode::View2D);
    v.mode = ViewMode::View2D;
    EXPECT_EQ(press(GLFW_KEY_3, v).view.mode, ViewMode::View3D);
    EXPECT_EQ(press(GLFW_KEY_KP_3, v).view.mode, ViewMode::View3D);
    // Pressing the mode already on keeps it (2 is not a toggle).
    EXPECT_EQ(press(GLFW_KEY_2, press(GLFW_KEY_2, v).view).view.mode, ViewMode::View2D);
}

TEST(InputMap, Key5TogglesThe3DOverlay) {
    const ViewState start = startView();
    ASSERT_TRUE(start.overlay3d);  // on at start, as the thesis
    const ViewState once = press(GLFW_KEY_5, start).view;
    EXPECT_FALSE(once.overlay3d);
    EXPECT_TRUE(press(GLFW_KEY_5, once).view.overlay3d);
}

TEST(InputMap, KeyBTogglesThePlanes) {
    const ViewState once = press(GLFW_KEY_B).view;
    EXPECT_FALSE(once.show_planes);
    EXPECT_TRUE(press(GLFW_KEY_B, once).view.show_planes);
}

TEST(InputMap, KeyPTogglesPerspectiveAndLeavesTheHomePose) {
    const ViewState once = press(GLFW_KEY_P).view;
    EXPECT_FALSE(once.camera.perspective);
    EXPECT_TRUE(once.home.perspective);
    EXPECT_TRUE(press(GLFW_KEY_P, once).view.camera.perspective);
}

TEST(InputMap, FunctionKeysChooseTheColourMode) {
    EXPECT_EQ(press(GLFW_KEY_F1).view.color, ColorMode::Slope);
    EXPECT_EQ(press(GLFW_KEY_F2).view.color, ColorMode::Neighbor);
    EXPECT_EQ(press(GLFW_KEY_F4).view.color, ColorMode::Kurtosis);
    EXPECT_EQ(press(GLFW_KEY_F5).view.color, ColorMode::TopPicks);
    EXPECT_EQ(press(GLFW_KEY_F6).view.color, ColorMode::Elevation);
    EXPECT_EQ(press(GLFW_KEY_F7).view.color, ColorMode::PSafe);
    EXPECT_EQ(press(GLFW_KEY_F8).view.color, ColorMode::Unseen);
    ViewState slope = startView();
    slope.color = ColorMode::Slope;
    EXPECT_EQ(press(GLFW_KEY_F3, slope).view.color, ColorMode::Threshold);
}

TEST(InputMap, KeyTTogglesStickySelection) {
    const ViewState once = press(GLFW_KEY_T).view;
    EXPECT_FALSE(once.sticky_selection);
    EXPECT_TRUE(press(GLFW_KEY_T, once).view.sticky_selection);
}

TEST(InputMap, KeyMSelectsEverySafeCellAndKeepsTheSelection) {
    GridAnalysis analysis;
    analysis.options.rows = 2;
    analysis.options.cols = 2;
    const Verdict verdicts[] = {Verdict::Safe, Verdict::Unsafe, Verdict::Unknown, Verdict::Safe};
    for (int k = 0; k < 4; ++k) {
        CellResult cell;
        cell.corners.fill(Eigen::Vector3d::Zero());  // Eigen leaves them uninitialised
        cell.row = k / 2;
        cell.col = k % 2;
        cell.verdict = verdicts[k];
        analysis.cells.push_back(cell);
    }
    ViewState v = startView();
    v.selection = {{0, 1}};
    const ViewState after = press(GLFW_KEY_M, v, &analysis).view;
    EXPECT_EQ(after.selection, (std::set<CellId>{{0, 0}, {0, 1}, {1, 1}}));
    // Without an analysis (nothing loaded) M does nothing.
    EXPECT_EQ(press(GLFW_KEY_M, v, nullptr).view.selection, v.selection);
}

TEST(InputMap, ArrowsTranslateXAndY) {
    const ViewState s = startView();
    EXPECT_FLOAT_EQ(press(GLFW_KEY_RIGHT).view.camera.x, s.camera.x + 0.25f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_LEFT).view.camera.x, s.camera.x - 0.25f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_UP).view.camera.y, s.camera.y - 0.25f);  // y points down
    EXPECT_FLOAT_EQ(press(GLFW_KEY_DOWN).view.camera.y, s.camera.y + 0.25f);
    // An arrow moves along its axis only.
    const CameraPose right = press(GLFW_KEY_RIGHT).view.camera;
    EXPECT_FLOAT_EQ(right.y, s.camera.y);
    EXPECT_FLOAT_EQ(right.z, s.camera.z);
    EXPECT_FLOAT_EQ(right.yaw, s.camera.yaw);
}

TEST(InputMap, ZAndXTranslateAlongPlusAndMinusZ) {
    const ViewState s = startView();
    EXPECT_FLOAT_EQ(press(GLFW_KEY_Z).view.camera.z, s.camera.z + 0.25f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_X).view.camera.z, s.camera.z - 0.25f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_Z).view.camera.x, s.camera.x);
}

TEST(InputMap, LettersTurnYawPitchAndRoll) {
    const ViewState s = startView();
    EXPECT_FLOAT_EQ(press(GLFW_KEY_A).view.camera.yaw, s.camera.yaw + 4.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_D).view.camera.yaw, s.camera.yaw - 4.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_W).view.camera.pitch, s.camera.pitch + 4.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_S).view.camera.pitch, s.camera.pitch - 4.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_Q).view.camera.roll, s.camera.roll + 4.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_E).view.camera.roll, s.camera.roll - 4.0f);
    const CameraPose a = press(GLFW_KEY_A).view.camera;
    EXPECT_FLOAT_EQ(a.pitch, s.camera.pitch);
    EXPECT_FLOAT_EQ(a.roll, s.camera.roll);
    EXPECT_FLOAT_EQ(a.x, s.camera.x);
}

TEST(InputMap, ZeroResetsToTheHomePose) {
    ViewState v = startView();
    v.camera.perspective = false;
    v.home.x = 0.5f;
    v.home.pivot_x = 0.5f;
    const ViewState after = press(GLFW_KEY_0, v).view;
    expectSameCamera(after.camera, v.home);
    EXPECT_FLOAT_EQ(after.camera.pivot_x, 0.5f);
    expectSameCamera(press(GLFW_KEY_KP_0, v).view.camera, v.home);
}

TEST(InputMap, PlusAndMinusChangeThePointSizeWithinLimits) {
    EXPECT_FLOAT_EQ(press(GLFW_KEY_EQUAL).view.point_size, 5.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_KP_ADD).view.point_size, 5.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_MINUS).view.point_size, 3.0f);
    EXPECT_FLOAT_EQ(press(GLFW_KEY_KP_SUBTRACT).view.point_size, 3.0f);
    // '+' is shift + '=' on most layouts: shift does not change a key's meaning.
    EXPECT_FLOAT_EQ(press(GLFW_KEY_EQUAL, startView(), nullptr, GLFW_MOD_SHIFT).view.point_size, 5.0f);
    ViewState small = startView();
    small.point_size = 1.0f;
    EXPECT_FLOAT_EQ(press(GLFW_KEY_MINUS, small).view.point_size, 1.0f);
    ViewState big = startView();
    big.point_size = 16.0f;
    EXPECT_FLOAT_EQ(press(GLFW_KEY_EQUAL, big).view.point_size, 16.0f);
}

TEST(InputMap, HTogglesTheHelp) {
    const ViewState once = press(GLFW_KEY_H).view;
    EXPECT_TRUE(once.show_help);
    EXPECT_FALSE(press(GLFW_KEY_H, once).view.show_help);
}

// Issue 10: the legend covers a corner of the view; G takes it away and brings it back.
TEST(InputMap, GTogglesTheColourBar) {
    ASSERT_TRUE(startView().show_color_bar);
    const ViewState once = press(GLFW_KEY_G).view;
    EXPECT_FALSE(once.show_color_bar);
    EXPECT_TRUE(press(GLFW_KEY_G, once).view.show_color_bar);
    EXPECT_STREQ(toString(ViewAction::ToggleColorBar), "toggle_color_bar");
}

TEST(InputMap, KeysForTheWindowComeBackAsCommands) {
    EXPECT_EQ(press(GLFW_KEY_F12).command, AppCommand::Screenshot);
    EXPECT_EQ(press(GLFW_KEY_K).command, AppCommand::Screenshot);
    EXPECT_EQ(press(GLFW_KEY_I).command, AppCommand::Open);
    EXPECT_EQ(press(GLFW_KEY_O).command, AppCommand::Save);
    EXPECT_EQ(press(GLFW_KEY_C).command, AppCommand::Capture);
    EXPECT_EQ(press(GLFW_KEY_L).command, AppCommand::ToggleLive);
    EXPECT_EQ(press(GLFW_KEY_TAB).command, AppCommand::TogglePanel);
    EXPECT_EQ(press(GLFW_KEY_ESCAPE).command, AppCommand::Quit);
    EXPECT_EQ(press(GLFW_KEY_3).command, AppCommand::None);
    // A command leaves the view state alone.
    const ViewState s = startView();
    const ViewState after = press(GLFW_KEY_O).view;
    expectSameCamera(after.camera, s.camera);
    EXPECT_EQ(after.mode, s.mode);
    EXPECT_EQ(after.color, s.color);
}

TEST(InputMap, ControlAndAltKeysAreNotOurs) {
    EXPECT_EQ(actionForKey(GLFW_KEY_S, GLFW_MOD_CONTROL), ViewAction::None);
    EXPECT_EQ(actionForKey(GLFW_KEY_Q, GLFW_MOD_ALT), ViewAction::None);
    EXPECT_EQ(actionForKey(GLFW_KEY_S, GLFW_MOD_SHIFT), ViewAction::PitchMinus);
    EXPECT_EQ(actionForKey(GLFW_KEY_J, 0), ViewAction::None);
}

TEST(InputMap, EveryActionHasAKey) {
    std::set<ViewAction> reachable;
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key) reachable.insert(actionForKey(key, 0));
    for (int a = static_cast<int>(ViewAction::View2D); a <= static_cast<int>(ViewAction::Quit); ++a)
        EXPECT_TRUE(reachable.count(static_cast<ViewAction>(a))) << toString(static_cast<ViewAction>(a));
}

// The names a state file and the report use: snake_case, one per action.
TEST(InputMap, ActionNamesAreSnakeCaseAndDistinct) {
    std::set<std::string> names;
    for (int a = static_cast<int>(ViewAction::View2D); a <= static_cast<int>(ViewAction::Quit); ++a) {
        const std::string name = toString(static_cast<ViewAction>(a));
        EXPECT_TRUE(std::regex_match(name, std::regex("[a-z0-9]+(_[a-z0-9]+)*"))) << name;
        EXPECT_TRUE(names.insert(name).second) << name << " twice";
    }
    EXPECT_STREQ(toString(ViewAction::ToggleLive), "toggle_live");
}

// F5's help names the colours the rings are drawn in (Okabe and Ito's, kPickColors), not medals.
TEST(InputMap, TheTopPicksHelpNamesTheRingsColours) {
    std::string f5;
    for (const KeyBinding& b : keyBindings())
        if (std::string(b.input) == "F5") f5 = b.effect;
    EXPECT_NE(f5.find("yellow, sky blue and purple"), std::string::npos) << f5;
    EXPECT_EQ(f5.find("gold"), std::string::npos) << f5;
}

TEST(InputMap, OnlyCameraMovesAreNavigation) {
    EXPECT_TRUE(isNavigation(actionForKey(GLFW_KEY_LEFT, 0)));
    EXPECT_TRUE(isNavigation(actionForKey(GLFW_KEY_Z, 0)));
    EXPECT_TRUE(isNavigation(actionForKey(GLFW_KEY_Q, 0)));
    EXPECT_FALSE(isNavigation(actionForKey(GLFW_KEY_5, 0)));
    EXPECT_FALSE(isNavigation(actionForKey(GLFW_KEY_0, 0)));
    EXPECT_FALSE(isNavigation(actionForKey(GLFW_KEY_T, 0)));
}

TEST(InputMap, AHeldKeyMovesAtItsRate) {
    ViewState v = startView();
    applyHeld(v, ViewAction::MoveRight, testSteps(), 0.5);  // 10 steps a second: 5 steps
    EXPECT_FLOAT_EQ(v.camera.x, 1.0f + 5 * 0.25f);
    applyHeld(v, ViewAction::YawMinus, testSteps(), 0.2);
    EXPECT_FLOAT_EQ(v.camera.yaw, 30.0f - 2 * 4.0f);
    applyHeld(v, ViewAction::ToggleOverlay, testSteps(), 1.0);  // not a navigation: nothing
    EXPECT_TRUE(v.overlay3d);
}

TEST(InputMap, LeftDragTurnsPitchAndYaw) {
    ViewState v = start3D();
    applyDrag(v, MouseButton::Left, false, 10, 4, testSteps(), kFitted);
    EXPECT_FLOAT_EQ(v.camera.pitch, 20.0f + 2.0f);  // the thesis: pitch -= (last.y - y) / 2
    EXPECT_FLOAT_EQ(v.camera.yaw, 30.0f - 5.0f);    // yaw += (last.x - x) / 2
    EXPECT_FLOAT_EQ(v.camera.roll, 10.0f);
    EXPECT_FLOAT_EQ(v.camera.x, 1.0f);
    expectSameImageView(v.image, ImageView{});  // the 2D view's zoom is not the 3D wheel's
}

// In 2D the wheel zooms the image about the cursor and leaves the 3D camera where it was.
TEST(InputMap, TheWheelIn2DZoomsTheImageAboutTheCursorNotTheCamera) {
    ViewState v = startView();
    ASSERT_EQ(v.mode, ViewMode::View2D);
    // The cursor over image point (0.25, 0.5) of the fitted image: window (200, 200).
    applyWheel(v, 2.0, testSteps(), ImagePointer{200.0f, 200.0f, kFitted});
    EXPECT_FLOAT_EQ(v.image.zoom, kImageZoomPerNotch * kImageZoomPerNotch);
    const ImageRect shown = viewedImageRect(kFitted, v.image);
    EXPECT_NEAR(shown.x + 0.25f * shown.width, 200.0f, 1e-3);
    EXPECT_NEAR(shown.y + 0.5f * shown.height, 200.0f, 1e-3);
    expectSameCamera(v.camera, startView().camera);
    applyWheel(v, -2.0, testSteps(), ImagePointer{200.0f, 200.0f, kFitted});  // back out again
    EXPECT_NEAR(v.image.zoom, 1.0f, 1e-6);
    EXPECT_NEAR(v.image.pan_x, 0.0f, 1e-6);
}

// In 2D a left or right drag pans the image with the cursor, the camera staying; shift changes
// nothing, there being no third axis to pan along.
TEST(InputMap, ADragIn2DPansTheImageNotTheCamera) {
    for (const MouseButton button : {MouseButton::Left, MouseButton::Right})
        for (const bool shift : {false, true}) {
            ViewState v = startView();
            v.image.zoom = 2.0f;
            applyDrag(v, button, shift, 40, -30, testSteps(), kFitted);
            EXPECT_FLOAT_EQ(v.image.pan_x, 40.0f / 400.0f);
            EXPECT_FLOAT_EQ(v.image.pan_y, -30.0f / 300.0f);
            EXPECT_FLOAT_EQ(v.image.zoom, 2.0f);
            const ImageRect before = viewedImageRect(kFitted, ImageView{2.0f, 0.0f, 0.0f});
            const ImageRect after = viewedImageRect(kFitted, v.image);
            EXPECT_NEAR(after.x - before.x, 40.0f, 1e-3);  // the image moved with the cursor
            EXPECT_NEAR(after.y - before.y, -30.0f, 1e-3);
            expectSameCamera(v.camera, startView().camera);
        }
}

// 0 resets both views: the camera to its home pose and the image to fitted.
TEST(InputMap, ZeroResetsTheCameraAndTheImage) {
    ViewState v = startView();
    v.image = {6.0f, 0.5f, -1.0f};
    const ViewState reset = press(GLFW_KEY_0, v).view;
    expectSameCamera(reset.camera, v.home);
    expectSameImageView(reset.image, ImageView{});
    EXPECT_EQ(reset.mode, ViewMode::View2D);
}

TEST(InputMap, ShiftLeftDragTurnsPitchAndRoll) {
    ViewState v = start3D();
    applyDrag(v, MouseButton::Left, true, 10, 4, testSteps(), kFitted);
    EXPECT_FLOAT_EQ(v.camera.pitch, 22.0f);
    EXPECT_FLOAT_EQ(v.camera.roll, 15.0f);  // roll -= (last.x - x) / 2
    EXPECT_FLOAT_EQ(v.camera.yaw, 30.0f);
}

TEST(InputMap, RightDragTranslatesXAndY) {
    ViewState v = start3D();
    applyDrag(v, MouseButton::Right, false, 10, -20, testSteps(), kFitted);
    EXPECT_FLOAT_EQ(v.camera.x, 1.0f + 0.1f);
    EXPECT_FLOAT_EQ(v.camera.y, 2.0f - 0.2f);
    EXPECT_FLOAT_EQ(v.camera.z, 7.0f);
    EXPECT_FLOAT_EQ(v.camera.pitch, 20.0f);
}

TEST(InputMap, ShiftRightDragTranslatesXAndZ) {
    ViewState v = start3D();
    applyDrag(v, MouseButton::Right, true, 10, -20, testSteps(), kFitted);
    EXPECT_FLOAT_EQ(v.camera.x, 1.1f);
    EXPECT_FLOAT_EQ(v.camera.z, 7.0f - 0.2f);
    EXPECT_FLOAT_EQ(v.camera.y, 2.0f);
}

TEST(InputMap, MiddleDragDoesNothing) {
    ViewState v = start3D();
    applyDrag(v, MouseButton::Middle, false, 30, 30, testSteps(), kFitted);
    expectSameCamera(v.camera, startView().camera);
    v.mode = ViewMode::View2D;
    applyDrag(v, MouseButton::Middle, false, 30, 30, testSteps(), kFitted);
    expectSameImageView(v.image, ImageView{});
}

TEST(InputMap, TheWheelTranslatesZ) {
    ViewState v = start3D();
    applyWheel(v, 2.0, testSteps(), ImagePointer{300, 200, kFitted});  // two notches away from the user: nearer
    EXPECT_FLOAT_EQ(v.camera.z, 7.0f - 1.5f);
    applyWheel(v, -1.0, testSteps(), ImagePointer{300, 200, kFitted});
    EXPECT_FLOAT_EQ(v.camera.z, 7.0f - 0.75f);
    EXPECT_FLOAT_EQ(v.camera.x, 1.0f);
}

TEST(InputMap, StepsScaleWithTheViewSoADragFollowsTheCursor) {
    // 90 degrees at 10 m shows 20 m over the viewport's height.
    const NavigationSteps s = NavigationSteps::forView(10.0f, 90.0f, 800);
    EXPECT_NEAR(s.drag_translate_per_px * 800, 20.0f, 1e-4);
    EXPECT_FLOAT_EQ(s.translate, 0.5f);
    EXPECT_FLOAT_EQ(s.wheel_translate, 1.0f);
    const NavigationSteps near = NavigationSteps::forView(1.0f, 90.0f, 800);
    EXPECT_NEAR(near.drag_translate_per_px * 800, 2.0f, 1e-5);
    // The rotation steps are the thesis's whatever the distance.
    EXPECT_FLOAT_EQ(s.rotate_deg, 3.0f);
    EXPECT_FLOAT_EQ(s.drag_rotate_deg_per_px, 0.5f);
}

TEST(InputMap, TheReferenceListsEveryRowOfTable1) {
    int table1 = 0;
    std::set<std::string> inputs;
    for (const KeyBinding& b : keyBindings()) {
        table1 += b.from_table1;
        EXPECT_TRUE(inputs.insert(b.input).second) << "listed twice: " << b.input;
        EXPECT_FALSE(std::string(b.effect).empty());
    }
    // Table 1's 29 rows, with Z/X, A/D, W/S and Q/E on one line each.
    EXPECT_EQ(table1, 25);
    for (const char* key : {"2", "3", "5", "B", "I", "C", "O", "M", "T", "0", "F1", "F2", "F3", "F4",
                            "Left drag", "Shift + left drag", "Right drag", "Shift + right drag", "Wheel"})
        EXPECT_TRUE(inputs.count(key)) << key;
}

}  // namespace
}  // namespace landsite::app
