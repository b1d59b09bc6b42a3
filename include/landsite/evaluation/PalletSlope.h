#pragma once
// The pallet's slope as landsite reads it from a scene, the measurement of the thesis's Table 7:
// there a person selected a part of the cloud on the pallet in the viewer and read the angle off
// the title bar; here the selection is every cell whose pixels all see the pallet's top (from the
// ground truth), so that no hand picks the cells.
#include <optional>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite {

struct PalletSlope {
    int cells = 0;  // cells wholly on the pallet's top with a plane and at least min_points points
    // Slope of the mean of those cells' normals (each weighted by its points), against the true
    // vertical: the selection's angle.
    std::optional<double> selection_deg;
    // The slope of the cell under the centre of the pallet's top, when that cell is wholly on it.
    std::optional<double> centre_cell_deg;
    double true_deg = 0;  // the pallet top's true slope
};

// Nothing is measured (cells 0) for a scene without a pallet.
PalletSlope measurePalletSlope(const GroundTruth& truth, const GridAnalysis& analysis);

}  // namespace landsite
