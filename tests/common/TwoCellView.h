#pragma once
// The smallest view model with a neighbour for every cell: one row of two square cells side by
// side, `size` image pixels a side (an image of 2 size x size), filled `left` and `right`. For the
// renderer's tests, with or without a GPU.
#include "landsite/render/ViewModel.h"

namespace landsite::test {

inline ViewModel twoCellView(int size, const Rgba& left = {}, const Rgba& right = {}) {
    ViewModel model;
    model.rows = 1;
    model.cols = 2;
    model.cells.resize(2);
    model.cells[0].pixels = {0, size, 0, size};
    model.cells[0].fill = left;
    model.cells[1].index = 1;
    model.cells[1].id = {0, 1};
    model.cells[1].pixels = {size, 2 * size, 0, size};
    model.cells[1].fill = right;
    return model;
}

}  // namespace landsite::test
