#include "landsite/evaluation/Table7.h"

#include <cmath>
#include <iterator>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Error.h"
#include "landsite/evaluation/EvaluationSuite.h"
#include "landsite/evaluation/PalletSlope.h"

namespace landsite {

SlopeSpread spreadOf(const std::vector<double>& readings) {
    SlopeSpread s;
    s.n = static_cast<int>(readings.size());
    if (readings.empty()) return s;
    for (double x : readings) s.mean += x;
    s.mean /= readings.size();
    if (readings.size() > 1) {
        for (double x : readings) s.sd += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(s.sd / (readings.size() - 1));
    }
    return s;
}

void Table7Options::check() const {
    if (seeds < 1) throw OptionsError("--seeds must be at least 1");
    if (!(height_m > 0) || !std::isfinite(height_m)) throw OptionsError("--heights: a height must be positive");
}

std::vector<Table7Row> measureTable7(const Table7Options& options, const AnalysisOptions& base,
                                     const StereoOptions& stereo,
                                     const std::function<void(const Table7Row&)>& on_row) {
    options.check();
    std::vector<Table7Row> rows;
    for (std::size_t t = 0; t < std::size(kTable7Tilts); ++t) {
        std::vector<double> selection, centre, sim_selection, sim_centre;
        for (int s = 0; s < options.seeds; ++s) {
            SuiteCase c;
            c.spec.scene = SynthSceneKind::Pallet;
            c.spec.seed = options.first_seed + static_cast<std::uint64_t>(s);
            c.spec.tilt_deg = kTable7Tilts[t];
            c.spec.camera_height_m = options.height_m;
            for (const SuiteFamily family : {SuiteFamily::Pallet, SuiteFamily::SimRig}) {
                if (family == SuiteFamily::SimRig && !options.with_sim) continue;
                c.family = family;
                const CaseScene cs = makeCaseScene(c, stereo);
                const GridAnalysis analysis =
                    analyzeScene(cs.scene, caseAnalysisOptions(base, Criteria::Landsite, cs.truth, c, stereo));
                const PalletSlope p = measurePalletSlope(cs.truth, analysis);
                const bool sim = family == SuiteFamily::SimRig;
                if (p.selection_deg) (sim ? sim_selection : selection).push_back(*p.selection_deg);
                if (p.centre_cell_deg) (sim ? sim_centre : centre).push_back(*p.centre_cell_deg);
            }
        }
        rows.push_back({kTable7Tilts[t], kTable7ViewerEstimates[t], spreadOf(selection), spreadOf(centre),
                        spreadOf(sim_selection), spreadOf(sim_centre)});
        if (on_row) on_row(rows.back());
    }
    return rows;
}

}  // namespace landsite
