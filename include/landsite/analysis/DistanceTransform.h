#pragma once
// Exact Euclidean distance transforms on a grid (Felzenszwalb and Huttenlocher 2012), what the
// clearances of the ground map (GroundMap.h), the footprint map (FootprintMap.h) and the landing
// sites are measured with.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace landsite {

// Squared centre-to-centre distances, in cells, from every cell of a rows x cols grid (row-major)
// to the nearest blocked one (1e12 where none is); with `edge_blocks` the ring beyond the grid
// counts as blocked. A blocked cell gets 0. The radius of the clear disc about a free cell, up to
// the near side of the blocked cell, is sqrt(d) - 0.5: exact along rows and columns, at most 0.21
// cell generous on a diagonal.
std::vector<double> squaredDistancesToBlocked(std::span<const std::uint8_t> blocked, int rows, int cols,
                                              bool edge_blocks);

// From one of those squared distances, the distance in cells from a cell's centre to the near side
// of the nearest blocked cell: the radius of the clear disc about it (0 on a blocked cell).
inline double clearRadiusCells(double squared_distance) {
    return std::max(0.0, std::sqrt(squared_distance) - 0.5);
}

}  // namespace landsite
