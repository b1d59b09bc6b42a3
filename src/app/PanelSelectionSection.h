#pragma once
// The panel's Selection section: sticky clicks, select safe, clear, the figures of the cell
// clicked last and the table of landing sites. What the cell table shows, and what a click on a
// site's row does, are worked out apart from ImGui.
#include <cstddef>
#include <string>
#include <vector>

#include "ViewerPanel.h"

namespace landsite::app {

void drawSelectionSection(ViewerSession& session);

// One row of the cell table: a figure's name and value ("Slope", "3.20°  ± 0.10°"), a figure the
// cell has no value for ("Kurtosis", "n/a"), the verdict (drawn in its colour), or one of the
// verdict's reasons (under it, with no name).
struct CellTableRow {
    enum class Kind { Figure, Missing, Verdict, Reason };
    Kind kind = Kind::Figure;
    std::string name, value;
    bool operator==(const CellTableRow&) const = default;
};
// The rows in the order the table draws them. A cell without a plane shows "Slope" as n/a and
// none of the plane's figures.
std::vector<CellTableRow> cellTableRows(const CellResult& cell);

// "1 cell selected", "3 cells selected".
std::string selectionCountLabel(std::size_t count);

// The heading over the cell table: "Cell (2, 3)", with "  (deselected)" when the last click took
// the cell out of the selection.
std::string cellHeading(CellId cell, bool selected);

// A click on a site's row: its cell becomes the one shown; selected as a click on the view selects,
// unless it is selected already, when it stays so.
void showSiteCell(ViewState& view, CellId cell);

}  // namespace landsite::app
