#pragma once
// What the panel's sections share: their colours and the small widgets that lay out a row.
// Private to the viewer; only the panel's files include it (it needs imgui.h).
#include <string>

#include <imgui.h>

#include "landsite/render/ColorMap.h"

namespace landsite::app {

inline const ImVec4 kMutedText{0.62f, 0.66f, 0.72f, 1.0f};
inline const ImVec4 kErrorText{1.0f, 0.45f, 0.40f, 1.0f};
inline const ImVec4 kWarningText{1.0f, 0.80f, 0.35f, 1.0f};
inline const ImVec4 kAccent{0.36f, 0.62f, 1.0f, 1.0f};

ImVec4 toImVec4(const Rgba& c);

// The gap between two sections.
void sectionGap();

// A label on the left, the widget filling the rest of the row: easier to scan than ImGui's
// label-on-the-right default.
void rowLabel(const char* label);

// The last item's tooltip, shown while it is hovered.
void helpMarker(const char* text);

// `text` as wide as `max_width` at most in the current font: whole if it fits, else "..." and as
// much of its end as fits (a path's end names the folder; its start is the same for every folder).
// Never cuts inside a UTF-8 character.
std::string elideFront(const std::string& text, float max_width);

}  // namespace landsite::app
