#pragma once
// What the viewer's input handlers (ViewerInput.cpp) decide without GLFW's window: which button
// a GLFW button is, when a press becomes a drag, when a held key repeats, what a drop of several
// files says.
#include <string>

#include "landsite/app/InputMap.h"

namespace landsite::app {

// A held navigation key starts repeating after this long (shorter presses move one step).
inline constexpr double kHeldDelaySeconds = 0.3;
// Pixels the mouse must travel with a button down before it is a drag, not a click.
inline constexpr double kDragThresholdPx = 4.0;

// GLFW's left and right buttons; every other button is taken for the middle one.
MouseButton mouseButtonFor(int glfw_button);

// True once the cursor is kDragThresholdPx or more from where the button went down.
bool isPastDragThreshold(double start_x, double start_y, double x, double y);

// True for a key held longer than kHeldDelaySeconds.
bool isRepeating(double held_seconds);

// What the window says when several files are dropped at once (only the first opens), e.g.
// "opening the first of the 3 files dropped"; empty for one file.
std::string dropNote(int count);

}  // namespace landsite::app
