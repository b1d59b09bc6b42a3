// Acceptance tests of the analysis against synthetic scenes whose truth is known (docs/synth.md):
// the pallet angles of the thesis's Table 7, an obstacle field, holes, and the three plane fits
// under stereo noise. A failure here means the analysis got a scene wrong, not a unit.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "FitSweep.h"
#include "SceneTruth.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::acceptance {
namespace {

constexpr double kTable7Tilts[] = {0.0, 4.10, 13.07, 15.89, 21.29, 26.52};

SynthSpec thesisPallet(double tilt) {
    SynthSpec spec;  // 640 x 480, f 493 px, B 0.12 m, 2.44 m, 0.15 px of disparity noise, seed 1
    spec.scene = SynthSceneKind::Pallet;
    spec.tilt_deg = tilt;
    return spec;
}

AnalysisOptions grid(int side) {
    AnalysisOptions o;  // the default fit
    o.rows = o.cols = side;
    return o;
}

TEST(PalletAcceptance, MeanNormalOfPalletCellsHasTheTiltAtThirtyByThirty) {
    for (const double tilt : kTable7Tilts) {
        const SyntheticScene s = makeScene(thesisPallet(tilt));
        const SceneObject& pallet = *s.truth.findObject(SurfaceLabel::Pallet);
        const AnalysisOptions options = grid(30);
        const GridAnalysis a = analyzeScene(s.scene, options);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int cells = 0;
        for (const CellResult& c : a.cells) {
            if (!c.has_plane || c.points < options.min_points) continue;
            if (!cellWhollyOn(s.truth, c.pixels, pallet.id, pallet.top_normal)) continue;
            sum += c.normal.dot(pallet.top_normal) >= 0 ? c.normal : Eigen::Vector3d(-c.normal);
            ++cells;
        }
        ASSERT_GE(cells, 100) << "tilt " << tilt;
        const double slope = slopeOf(sum, s.truth.up);
        EXPECT_NEAR(slope, tilt, 0.5) << "tilt " << tilt << " over " << cells << " cells";
        EXPECT_LT(angleDeg(sum, pallet.top_normal), 0.5) << "tilt " << tilt;
    }
}

TEST(PalletAcceptance, CentreCellOfThePalletHasTheTiltAtFifteenByFifteen) {
    for (const double tilt : kTable7Tilts) {
        const SyntheticScene s = makeScene(thesisPallet(tilt));
        const SceneObject& pallet = *s.truth.findObject(SurfaceLabel::Pallet);
        const Eigen::Vector3d top_centre = pallet.centre + 0.5 * pallet.size.z() * pallet.axes.col(2);
        const StereoCamera& cam = s.truth.camera;
        const int i = static_cast<int>(cam.cy + cam.focal_px * top_centre.y() / top_centre.z());
        const int j = static_cast<int>(cam.cx + cam.focal_px * top_centre.x() / top_centre.z());
        const GridAnalysis a = analyzeScene(s.scene, grid(15));
        const CellResult& c = a.cell(i * 15 / cam.height, j * 15 / cam.width);
        ASSERT_TRUE(cellWhollyOn(s.truth, c.pixels, pallet.id, pallet.top_normal)) << "tilt " << tilt;
        ASSERT_TRUE(c.has_plane) << "tilt " << tilt;
        EXPECT_NEAR(c.slope_deg, tilt, 1.0) << "tilt " << tilt << ", " << c.points << " points";
    }
}

TEST(ObstacleAcceptance, NoHazardousCellIsCalledSafe) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SyntheticScene s = makeScene(spec);
    const AnalysisOptions options = grid(30);
    const GridAnalysis a = analyzeScene(s.scene, options);
    // Truly hazardous: the surface under the cell's points rises by more than the residual limit
    // (an obstacle's edge, the step, debris), or its true mean normal is steeper than the slope
    // limit (the ramp, the sides of boxes and barrels).
    int hazardous = 0, partly_steep_safe = 0;
    for (int r = 0; r < options.rows; ++r)
        for (int c = 0; c < options.cols; ++c) {
            const CellHazard h = cellHazard(s.scene, s.truth, a, r, c, options.max_slope_deg);
            const CellResult& cell = a.cell(r, c);
            if (!h.hazardous(options.max_residual_m, options.max_slope_deg)) {
                // A cell that only straddles the foot of the ramp or the shoulder of a barrel is
                // judged by its mean tilt, as the thesis's plane test does; counted, not failed.
                partly_steep_safe += h.steep_share > 0.1 && cell.verdict == Verdict::Safe;
                continue;
            }
            ++hazardous;
            EXPECT_NE(cell.verdict, Verdict::Safe)
                << "cell " << r << "," << c << ": true height range " << h.height_range_m << " m, true slope "
                << h.mean_slope_deg << ", " << h.points << " points; fitted slope " << cell.slope_deg
                << ", max residual " << cell.max_residual_m;
        }
    EXPECT_GT(hazardous, 150);
    std::printf("%d truly hazardous cells; %d safe cells hold some surface steeper than the limit\n", hazardous,
                partly_steep_safe);
}

TEST(ObstacleAcceptance, ClearFlatAreasAreFound) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SyntheticScene s = makeScene(spec);
    AnalysisOptions options = grid(30);
    options.max_sites = 1000;  // every site, not the ten best
    // The model's clear areas are 1.05 x 0.57 m and 0.8 x 0.6 m: the default vehicle (a 0.5 m
    // radius) fits in neither, and the analysis rightly finds no site for it. A small one fits.
    EXPECT_TRUE(analyzeScene(s.scene, options).sites.empty());
    options.vehicle_radius_m = 0.2;
    options.margin_m = 0.05;
    const GridAnalysis a = analyzeScene(s.scene, options);
    ASSERT_FALSE(s.truth.clear_areas.empty());
    for (const ClearArea& area : s.truth.clear_areas) {
        int cells = 0, judged = 0, safe = 0;
        for (const CellResult& c : a.cells) {
            if (!cellInside(s.truth, c.pixels, area)) continue;
            ++cells;
            judged += c.points >= options.min_points;  // textureless blobs leave some cells empty
            safe += c.verdict == Verdict::Safe;
        }
        ASSERT_GE(cells, 20) << area.name;
        // Most of the area's cells are safe, and two thirds of those with points to judge.
        EXPECT_GT(safe, cells / 2) << area.name << ": " << safe << " of " << cells << " cells safe";
        EXPECT_GE(3 * safe, 2 * judged) << area.name << ": " << safe << " of " << judged << " judged cells safe";
        int sites = 0;
        for (const LandingSite& l : a.sites) sites += area.contains(l.centroid.x(), l.centroid.y());
        EXPECT_GT(sites, 0) << "no landing site in the clear area " << area.name;
        std::printf("clear area %s: %d of %d cells safe (%d judged), %d landing sites\n", area.name.c_str(), safe,
                    cells, judged, sites);
    }
}

TEST(HolesAcceptance, CellsInHolesAreUnknown) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Holes;
    const SyntheticScene s = makeScene(spec);
    const GridAnalysis a = analyzeScene(s.scene, grid(30));
    int in_holes = 0;
    for (const CellResult& c : a.cells) {
        if (!cellAllHole(s.truth, c.pixels)) continue;
        ++in_holes;
        EXPECT_EQ(c.points, 0);
        EXPECT_EQ(c.verdict, Verdict::Unknown) << "cell " << c.row << "," << c.col;
        EXPECT_TRUE(c.reasons & kTooFewPoints);
    }
    EXPECT_GE(in_holes, 30);
    // The ground around the holes is judged: most cells with no hole pixel are safe.
    int open = 0, judged = 0, safe = 0;
    for (const CellResult& c : a.cells) {
        bool touches = false;
        for (int i = c.pixels.y0; i < c.pixels.y1 && !touches; ++i)
            for (int j = c.pixels.x0; j < c.pixels.x1 && !touches; ++j) touches = s.truth.label(i, j) == SurfaceLabel::Hole;
        if (touches) continue;
        ++open;
        judged += c.points >= 20;
        safe += c.verdict == Verdict::Safe;
    }
    EXPECT_GT(safe, open / 2) << safe << " of " << open;
    EXPECT_GE(3 * safe, 2 * judged) << safe << " of " << judged << " judged";
}

// A short version of docs/accuracy.md's sweep: pallets in the middle and off to the side of the
// image. Off the optical axis the noise runs along slanted rays, which biases fits that treat the
// points' x, y, z noise as independent; the disparity fit is least squares where the noise is.
TEST(FitComparison, DisparityFitIsTheMostAccurateUnderRayNoise) {
    std::array<FitErrors, 3> centre, side, tilted;
    for (const double tilt : {0.0, 15.89, 26.52}) {
        FitCase fc;
        fc.tilt_deg = tilt;
        const CaseErrors c = measureFits(fc);
        fc.x_m = 0.75;
        const CaseErrors o = measureFits(fc);
        for (std::size_t m = 0; m < 3; ++m) {
            centre[m].append(c.pallet[m]);
            side[m].append(o.pallet[m]);
            if (tilt > 0) {
                tilted[m].append(c.pallet[m]);
                tilted[m].append(o.pallet[m]);
            }
        }
    }
    for (std::size_t m = 0; m < 3; ++m) {
        std::printf("%-9s centre: %4zu cells, rms normal error %.2f deg; off-centre: %4zu cells, %.2f deg; "
                    "tilted pallets: mean slope error %+.2f deg\n",
                    toString(kFitMethods[m]), centre[m].normal_err_deg.size(), rms(centre[m].normal_err_deg),
                    side[m].normal_err_deg.size(), rms(side[m].normal_err_deg), mean(tilted[m].slope_err_deg));
        ASSERT_GT(side[m].slope_err_deg.size(), 100u);
    }
    const std::size_t tls = 0, ols = 1, disparity = 2;
    for (const auto* set : {&centre, &side}) {
        EXPECT_LT(rms((*set)[disparity].normal_err_deg), rms((*set)[ols].normal_err_deg));
        EXPECT_LT(rms((*set)[disparity].normal_err_deg), rms((*set)[tls].normal_err_deg));
    }
    // The disparity fit's slope is unbiased on tilted pallets: the mean error of some hundreds of
    // cells, each within about 2 degrees, stays within a quarter of a degree.
    EXPECT_LT(std::abs(mean(tilted[disparity].slope_err_deg)), 0.25);
}

}  // namespace
}  // namespace landsite::acceptance
