// What the viewer's input handlers decide apart from the window: GLFW's buttons, the drag
// threshold, the held keys' delay, the note for several dropped files. The handlers themselves
// run in a real window in ViewerWindow_test.cpp.
#include "ViewerInput.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace landsite::app {
namespace {

TEST(ViewerInput, GlfwsLeftAndRightAreTheirsAndAnyOtherButtonIsTheMiddle) {
    EXPECT_EQ(mouseButtonFor(GLFW_MOUSE_BUTTON_LEFT), MouseButton::Left);
    EXPECT_EQ(mouseButtonFor(GLFW_MOUSE_BUTTON_RIGHT), MouseButton::Right);
    EXPECT_EQ(mouseButtonFor(GLFW_MOUSE_BUTTON_MIDDLE), MouseButton::Middle);
    EXPECT_EQ(mouseButtonFor(GLFW_MOUSE_BUTTON_5), MouseButton::Middle);
}

TEST(ViewerInput, APressIsADragOnceTheCursorIsFourPixelsAway) {
    EXPECT_FALSE(isPastDragThreshold(100, 100, 103, 100));
    EXPECT_TRUE(isPastDragThreshold(100, 100, 104, 100));
    EXPECT_TRUE(isPastDragThreshold(100, 100, 97, 97));  // 4.24 px diagonally
    EXPECT_FALSE(isPastDragThreshold(100, 100, 102, 102));
}

TEST(ViewerInput, AHeldKeyRepeatsAfterThreeTenthsOfASecond) {
    EXPECT_FALSE(isRepeating(0.0));
    EXPECT_FALSE(isRepeating(0.3));
    EXPECT_TRUE(isRepeating(0.31));
}

TEST(ViewerInput, SeveralDroppedFilesAreSaidToOpenOnlyTheFirst) {
    EXPECT_EQ(dropNote(1), "");
    EXPECT_EQ(dropNote(3), "opening the first of the 3 files dropped");
}

}  // namespace
}  // namespace landsite::app
