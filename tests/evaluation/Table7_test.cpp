// Table 7 measured: each tilt's row reads the pallet's slope, and the spread of readings.
#include "landsite/evaluation/Table7.h"

#include <cmath>
#include <iterator>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"
#include "landsite/evaluation/EvaluationSuite.h"

namespace landsite {
namespace {

TEST(Table7, SpreadIsTheMeanAndSampleDeviation) {
    const SlopeSpread s = spreadOf({1.0, 2.0, 6.0});
    EXPECT_EQ(s.n, 3);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_DOUBLE_EQ(s.sd, std::sqrt(7.0));  // (4 + 1 + 9) / (3 - 1)
    const SlopeSpread one = spreadOf({4.5});
    EXPECT_EQ(one.n, 1);
    EXPECT_DOUBLE_EQ(one.mean, 4.5);
    EXPECT_DOUBLE_EQ(one.sd, 0.0);
    EXPECT_EQ(spreadOf({}).n, 0);
}

TEST(Table7, EachTiltIsReadOffThePallet) {
    Table7Options o;
    o.seeds = 1;
    int rows_seen = 0;
    const std::vector<Table7Row> rows = measureTable7(o, AnalysisOptions{}, {}, [&](const Table7Row&) { ++rows_seen; });
    ASSERT_EQ(rows.size(), std::size(kTable7Tilts));
    EXPECT_EQ(rows_seen, static_cast<int>(rows.size()));
    for (std::size_t t = 0; t < rows.size(); ++t) {
        const Table7Row& r = rows[t];
        EXPECT_EQ(r.truth_deg, kTable7Tilts[t]);
        EXPECT_EQ(r.thesis_viewer_deg, kTable7ViewerEstimates[t]);
        ASSERT_EQ(r.synth_selection.n, 1) << r.truth_deg;
        // The selection averages about a hundred cells' normals: within a degree of the truth.
        EXPECT_NEAR(r.synth_selection.mean, r.truth_deg, 1.0) << r.truth_deg;
        EXPECT_EQ(r.sim_selection.n, 0) << "no sim rig unless asked";
        EXPECT_EQ(r.sim_centre_cell.n, 0);
    }
}

TEST(Table7, OptionsNameTheirFlag) {
    Table7Options o;
    o.seeds = 0;
    EXPECT_THROW(
        {
            try {
                o.check();
            } catch (const OptionsError& e) {
                EXPECT_NE(std::string(e.what()).find("--seeds"), std::string::npos) << e.what();
                throw;
            }
        },
        OptionsError);
    o.seeds = 1;
    o.height_m = -1;
    EXPECT_THROW(o.check(), OptionsError);
}

}  // namespace
}  // namespace landsite
