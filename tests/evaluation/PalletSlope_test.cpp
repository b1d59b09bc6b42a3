// The Table 7 measurement on synthetic pallets.
#include "landsite/evaluation/PalletSlope.h"

#include <gtest/gtest.h>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

TEST(PalletSlope, SelectionOfThePalletHasItsTilt) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.tilt_deg = 21.29;
    const SyntheticScene s = makeScene(spec);
    const GridAnalysis a = analyzeScene(s.scene, AnalysisOptions{});
    const PalletSlope p = measurePalletSlope(s.truth, a);
    EXPECT_NEAR(p.true_deg, 21.29, 1e-6);
    EXPECT_GT(p.cells, 80);  // about 120 cells of 30 x 30 lie wholly on the 1.2 x 0.8 m top
    ASSERT_TRUE(p.selection_deg.has_value());
    EXPECT_NEAR(*p.selection_deg, 21.29, 0.5);
    ASSERT_TRUE(p.centre_cell_deg.has_value());
    EXPECT_NEAR(*p.centre_cell_deg, 21.29, 4.0);  // one cell: about 2 degrees of noise (docs/accuracy.md)
}

TEST(PalletSlope, NothingWithoutAPallet) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Holes;
    const SyntheticScene s = makeScene(spec);
    const PalletSlope p = measurePalletSlope(s.truth, analyzeScene(s.scene, AnalysisOptions{}));
    EXPECT_EQ(p.cells, 0);
    EXPECT_FALSE(p.selection_deg.has_value());
    EXPECT_FALSE(p.centre_cell_deg.has_value());
}

}  // namespace
}  // namespace landsite
