#pragma once
// The thesis's hit list: which cells are selected (drawn white) and which was clicked last (its
// figures go in the title bar). Pure functions over ViewState.
#include <optional>

#include "landsite/render/ViewState.h"

namespace landsite {
struct GridAnalysis;
}

namespace landsite::app {

// A click that picked `cell` (or nothing, for a click beside the grid).
//   sticky on:  the cell is toggled in the selection; a miss changes nothing.
//   sticky off: the selection becomes just that cell; a miss clears it (the thesis cleared the
//               hit list before every pick when sticky selection was off).
// The clicked cell becomes the last selected one, even when the click deselected it, so that its
// figures stay in view.
void clickCell(ViewState& view, std::optional<CellId> cell);

// Key M: adds every safe cell of the analysis to the selection (the thesis's "select all planes
// that qualify as landing sites"). Returns how many cells were added.
int selectSafeCells(ViewState& view, const GridAnalysis& analysis);

// Drops selected cells that are outside a rows x cols grid (after the grid changed).
void clipSelection(ViewState& view, int rows, int cols);

}  // namespace landsite::app
