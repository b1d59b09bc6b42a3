#pragma once
// What the ground truth of a synthetic scene says about one analysis cell: whether it lies wholly
// on one surface, whether the surface under its points is truly hazardous, whether it is truly
// clear ground. Judged pixel by pixel from GroundTruth (landsite/synth/GroundTruth.h); used by the
// evaluation (SceneScore.h) and by the analysis's acceptance tests.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GridBinning.h"
#include "landsite/core/Scene.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite {

// The angle of a plane with this normal against the vertical `up`, degrees (normals are lines:
// n and -n give the same slope).
double slopeAgainstDeg(const Eigen::Vector3d& normal, const Eigen::Vector3d& up);
// The angle between two lines, degrees, 0 to 90.
double lineAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Height of a true camera-frame point above the scene's true ground plane (objects[0]), measured
// along the true vertical. Tilted ground is at height 0 everywhere; a box on it at its height.
double heightAboveTrueGround(const GroundTruth& truth, const Eigen::Vector3d& point);

// Every pixel of the cell sees object `id` through a face with normal `face` (no hole either).
bool cellWhollyOn(const GroundTruth& truth, const GridBinning::PixelBounds& cell, int id, const Eigen::Vector3d& face);

// The truth of a cell over the pixels that gave it points: what the analysis could have seen.
struct CellHazard {
    int points = 0;
    double height_range_m = 0;  // highest minus lowest true surface height (above level ground)
    // The true surface's departure from one plane: the spread of the true points about the plane
    // through their centroid with their mean true normal. A face of one plane (a tilted pallet,
    // sloped ground) has 0; an edge, a step or debris about its height.
    double relief_m = 0;
    double mean_slope_deg = 0;  // slope of the mean of the true normals: the cell's true tilt
    double steep_share = 0;     // share of the points on a surface steeper than the slope limit

    // An edge, a step or an obstacle higher than `max_step_m` (relief), or a mean slope over the
    // limit.
    bool hazardous(double max_step_m, double max_slope_deg) const {
        return points > 0 && (relief_m > max_step_m || mean_slope_deg > max_slope_deg);
    }
};

// The hazard under `point_indices` (indices into scene.points, e.g. GridBinning::cell(r, c)).
// Whether a point of `point_indices` lies within `distance_m` (along the ground) of a true height
// change over `step_m`, or next to one in the image (an occluding edge hides the ground between):
// the cell holds part of an edge, even where its points do not span it
// (issue 9's measure: "a quarter of their pixels within 2 cm of a height change over 5 cm").
bool holdsAnEdge(const Scene& scene, const GroundTruth& truth, std::span<const std::uint32_t> point_indices,
                 double distance_m, double step_m);

CellHazard cellHazard(const Scene& scene, const GroundTruth& truth, std::span<const std::uint32_t> point_indices,
                      double max_slope_deg);

// Truly clear ground, judged without the points: every pixel of the cell and of its (up to 8)
// neighbouring cells sees the ground (object 0, holes included: the ground is there even where
// stereo sees nothing), on a surface no steeper than `max_slope_deg`. The ring of neighbours keeps
// the cells beside an object out: the analysis compares each cell with its neighbours, so such a
// cell cannot be judged on its own.
// One flag per cell of `binning`'s grid, row-major.
std::vector<std::uint8_t> trulyClearCells(const GroundTruth& truth, const GridBinning& binning, double max_slope_deg);

}  // namespace landsite
