#pragma once
// What the ground truth of a synthetic scene says about one analysis cell, in the names the
// acceptance tests and the fit-accuracy sweep use. The judgements themselves are the evaluation
// layer's (landsite/evaluation/CellTruth.h), so that these tests and `landsite evaluate` judge a
// cell alike.
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Units.h"
#include "landsite/evaluation/CellTruth.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::acceptance {

inline double slopeOf(const Eigen::Vector3d& normal, const Eigen::Vector3d& up) { return slopeAgainstDeg(normal, up); }
inline double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return lineAngleDeg(a, b); }

using landsite::CellHazard;
using landsite::cellWhollyOn;

// Every pixel of the cell sees a ground point inside `area`.
inline bool cellInside(const GroundTruth& t, const GridBinning::PixelBounds& b, const ClearArea& area) {
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j) {
            if (t.object_ids[t.index(i, j)] != 0) return false;
            const Eigen::Vector3d p = t.point(i, j);
            if (!area.contains(p.x(), p.y())) return false;
        }
    return true;
}

// Every pixel of the cell is a hole.
inline bool cellAllHole(const GroundTruth& t, const GridBinning::PixelBounds& b) {
    for (int i = b.y0; i < b.y1; ++i)
        for (int j = b.x0; j < b.x1; ++j)
            if (t.label(i, j) != SurfaceLabel::Hole) return false;
    return true;
}

// The truth under the points of cell (r, c) of `a`.
inline CellHazard cellHazard(const Scene& scene, const GroundTruth& t, const GridAnalysis& a, int r, int c,
                             double max_slope_deg) {
    return landsite::cellHazard(scene, t, a.binning.cell(r, c), max_slope_deg);
}

}  // namespace landsite::acceptance
