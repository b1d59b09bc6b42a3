#include "landsite/app/Selection.h"

#include <iterator>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite::app {

void clickCell(ViewState& view, std::optional<CellId> cell) {
    if (!view.sticky_selection) {
        view.selection.clear();
        if (!cell) {
            view.has_last_selected = false;
            return;
        }
        view.selection.insert(*cell);
    } else {
        if (!cell) return;
        // Toggle: a second click on a selected cell takes it out, as the thesis's Hits.Toggle.
        if (!view.selection.erase(*cell)) view.selection.insert(*cell);
    }
    view.has_last_selected = true;
    view.last_selected = *cell;
}

int selectSafeCells(ViewState& view, const GridAnalysis& analysis) {
    int added = 0;
    for (const CellResult& cell : analysis.cells)
        if (cell.verdict == Verdict::Safe && view.selection.insert({cell.row, cell.col}).second)
            ++added;
    return added;
}

void clipSelection(ViewState& view, int rows, int cols) {
    const auto inside = [&](const CellId& id) {
        return id.first >= 0 && id.first < rows && id.second >= 0 && id.second < cols;
    };
    for (auto it = view.selection.begin(); it != view.selection.end();)
        it = inside(*it) ? std::next(it) : view.selection.erase(it);
    if (view.has_last_selected && !inside(view.last_selected)) view.has_last_selected = false;
}

}  // namespace landsite::app
