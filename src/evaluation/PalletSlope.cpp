#include "landsite/evaluation/PalletSlope.h"

#include <cmath>

#include "landsite/evaluation/CellTruth.h"

namespace landsite {

PalletSlope measurePalletSlope(const GroundTruth& truth, const GridAnalysis& analysis) {
    PalletSlope out;
    const SceneObject* pallet = truth.findObject(SurfaceLabel::Pallet);
    if (!pallet) return out;
    out.true_deg = slopeAgainstDeg(pallet->top_normal, truth.up);
    const int min_points = analysis.options.min_points;

    auto onTop = [&](const CellResult& c) {
        return c.has_plane && c.points >= min_points && cellWhollyOn(truth, c.pixels, pallet->id, pallet->top_normal);
    };
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const CellResult& c : analysis.cells) {
        if (!onTop(c)) continue;
        // Normals are lines: turn each toward the pallet's before adding.
        const Eigen::Vector3d n = c.normal.dot(pallet->top_normal) >= 0 ? c.normal : Eigen::Vector3d(-c.normal);
        sum += c.points * n;
        ++out.cells;
    }
    if (out.cells > 0) out.selection_deg = slopeAgainstDeg(sum, truth.up);

    // The centre of the top face, projected into the reference image.
    const Eigen::Vector3d top = pallet->centre + 0.5 * pallet->size.z() * pallet->axes.col(2);
    const StereoCamera& cam = truth.camera;
    if (top.z() <= 0) return out;
    const double i = cam.cy + cam.focal_px * top.y() / top.z();
    const double j = cam.cx + cam.focal_px * top.x() / top.z();
    if (i < 0 || j < 0 || i >= cam.height || j >= cam.width) return out;
    const int r = static_cast<int>(std::floor(i)) * analysis.rows() / cam.height;
    const int c = static_cast<int>(std::floor(j)) * analysis.cols() / cam.width;
    const CellResult& centre = analysis.cell(r, c);
    if (onTop(centre)) out.centre_cell_deg = centre.slope_deg;
    return out;
}

}  // namespace landsite
