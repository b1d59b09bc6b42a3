#pragma once
// The thesis's Table 7 measured again: the pallet's slope at its six tilts (kTable7Tilts), as the
// mean and spread over seeds of landsite's reading (PalletSlope.h), on synth's pallet and, when
// asked, on the sim rig's stereo pairs of it.
#include <cstdint>
#include <functional>
#include <vector>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite {

// Mean and sample standard deviation of n readings (sd 0 for one, both 0 for none).
struct SlopeSpread {
    double mean = 0, sd = 0;
    int n = 0;
};
SlopeSpread spreadOf(const std::vector<double>& readings);

struct Table7Options {
    int seeds = 10;
    std::uint64_t first_seed = 1;
    double height_m = 2.44;
    bool with_sim = false;  // also the sim rig's views through the stereo pipeline
    void check() const;     // throws OptionsError naming the flag (--seeds, --heights)
};

struct Table7Row {
    double truth_deg = 0, thesis_viewer_deg = 0;
    SlopeSpread synth_selection, synth_centre_cell;
    SlopeSpread sim_selection, sim_centre_cell;  // n 0 without the sim rig
};

// One row per tilt, in kTable7Tilts' order; each scene analysed with `base` and its true vertical.
// `on_row` is given each row as soon as it is measured (a table printed as it grows).
std::vector<Table7Row> measureTable7(const Table7Options& options, const AnalysisOptions& base,
                                     const StereoOptions& stereo = {},
                                     const std::function<void(const Table7Row&)>& on_row = {});

}  // namespace landsite
