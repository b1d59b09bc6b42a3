#pragma once
// A descent's memory, the thesis's future work: "keep a memory of previously identified acceptable
// landing sites and use them in a weighted estimate". Each frame's elevation map (ElevationMap.h)
// is fused into one map fixed on the ground, height by height, as a Gaussian elevation map is
// (Tomita and Ho 2024): each cell's mean height is the inverse-variance weighted mean of what the
// frames measured, its sigma shrinks as frames agree, and the landing decision of a single frame
// (FootprintMap.h, p_safe against --confidence) is then made on the fused map.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/ElevationMap.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/analysis/LandingSites.h"

namespace landsite {

struct MemoryOptions {
    // The share of the memory's information (its inverse variance) a new frame leaves in place, in
    // [0, 1): older frames count less and less, so the memory follows ground that settles or a
    // pose that drifts. 0: the newest frame wherever it sees.
    double decay = 0.9;
    void check() const;  // throws OptionsError naming --memory-decay
};

// A frame whose mean height lies further than this many sigmas of the difference from the
// memory's (sqrt(sigma_memory^2 + sigma_frame^2)) is not noise about the same ground: something
// moved into or out of the column, or the pose is off. The cell then takes the frame's figures
// outright, so that a thing that appears is in the way at once. Two Gaussians of the same ground
// differ by more by chance once in 370 cells.
inline constexpr double kMemoryAgreeSigmas = 3.0;

class GroundMemory {
public:
    explicit GroundMemory(MemoryOptions options = {});

    // Fuses one frame's elevation map. `offset` is where that frame's ground origin lies in the
    // first frame's ground coordinates (zero for a camera descending straight down). The first frame
    // fixes the memory's raster: its resolution, and its extent grown by half on every side (at
    // most 2048 cells a side). Each memory cell takes the frame's cell under its centre:
    // - a cell with points that the frame sees whole: its mean becomes the inverse-variance weighted
    //   mean of the memory's (its weight times decay) and the frame's, and its sigma
    //   1 / sqrt(decay / sigma_memory^2 + 1 / sigma_frame^2); where the two disagree
    //   (kMemoryAgreeSigmas), or the memory held nothing, the frame's outright. The column's
    //   count, point noise, spread and lowest, highest and second highest points are the newest
    //   frame's: a thin thing or an overhang is judged on what the camera sees now;
    // - a one-cell gap the frame filled fills a memory cell that knows nothing better;
    // - unknown ground, or ground the view's edge cuts, changes nothing; ground off the raster is
    //   dropped.
    // A frame without a map (no ground found) adds nothing; an offset that is not finite, or a
    // frame of another resolution than the first, is an InputError.
    void add(const ElevationMap& frame, const Eigen::Vector2d& offset = Eigen::Vector2d::Zero());

    // The fused map in the first frame's ground coordinates. It has no camera (camera.valid false):
    // remembered ground need not be in the newest view.
    const ElevationMap& fused() const { return fused_; }
    // Per cell of fused(): the frames whose heights its mean holds since it was last set outright.
    const std::vector<std::uint16_t>& frameCounts() const { return frame_counts_; }
    int frames() const { return frames_; }
    void clear();

private:
    MemoryOptions options_;
    ElevationMap fused_;
    std::vector<std::uint16_t> frame_counts_;
    int frames_ = 0;
};

// The memory's landing sites for the frame just added with `offset`: the vehicle's footprint tried
// on the fused map seen from that frame (ground coordinates and distances from the point below its
// camera; evaluateFootprints and findMapSites under frame.options), each site then placed in that
// frame's image (row, col of its cell). A remembered site that frame does not see has
// row = col = -1. None under the thesis's criteria, which have no elevation map.
std::vector<LandingSite> rememberedSites(const GroundMemory& memory, const GridAnalysis& frame,
                                         const Eigen::Vector2d& offset);

}  // namespace landsite
