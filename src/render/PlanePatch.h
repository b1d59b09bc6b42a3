#pragma once
// The patch of each cell's plane that the views draw (the 3D view's planes, the 2D view's overlay
// of selected cells): rectangles on the plane over the cell's own points. GL-free; private to the
// renderer.
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/GridAnalysis.h"

namespace landsite {

// Corners in the order (0,0) (1,0) (1,1) (0,1) of the rectangle's own axes.
using PatchQuad = std::array<Eigen::Vector3d, 4>;
// One quad for each run of the cell's points along its plane.
using PlanePatch = std::vector<PatchQuad>;

// Where `cell`'s plane is drawn, from `points` (the cell's, metres, camera frame) projected onto
// it. The rectangle that holds them runs along the plane's image-x and image-y axes (planeAxes, as
// CellResult::corners) unless they lie along a slant, where one along their own principal
// directions is smaller. A cell across a depth jump (a table's edge over the floor) has its points
// in two runs along the rays with nothing between, and its plane, fitted through both, nearly
// holds the rays: the rectangle of both would be a spike across the empty gap, metres long. So
// the rectangle is cut where the points leave a gap along its length about as wide as the strip
// is across (3/4 to 3/2 of it), and each run (of 5 % of the points or more; the largest always)
// is drawn on its own.
// The cell's corners when it has no plane or `points` is empty.
PlanePatch planePatch(std::span<const Eigen::Vector3d> points, const CellResult& cell);

// Every cell's patch, row-major as analysis.cells, from `points` (the scene's positions, indexed
// as scene.points) grouped by analysis.binning. Cells' corners as they are when the binning does
// not match the cells (an analysis made by hand, without binning).
std::vector<PlanePatch> planePatches(std::span<const Eigen::Vector3f> points, const GridAnalysis& analysis);

}  // namespace landsite
