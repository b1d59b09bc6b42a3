#pragma once
// A descent's memory, the thesis's future work: "keep a memory of previously identified acceptable
// landing sites and use them in a weighted estimate". Each frame's ground map is fused into a
// raster fixed on the ground with an exponential memory (PX4's safe landing planner smooths its
// cells with 0.9), so a site seen safe frame after frame outweighs one frame's noise.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/GroundMap.h"
#include "landsite/analysis/LandingSites.h"

namespace landsite {

struct MemoryOptions {
    double decay = 0.9;         // weight of the memory against a new observation, in [0, 1)
    double safe_belief = 0.5;   // a fused pixel is Safe when its belief is at least this
    void check() const;         // throws OptionsError naming --memory-decay / --memory-threshold
};

class GroundMemory {
public:
    explicit GroundMemory(MemoryOptions options = {});

    // Fuses one frame's map. `offset` is where that frame's ground origin lies in the first
    // frame's ground coordinates (zero for a camera descending straight down). The first frame
    // fixes the memory's raster: its resolution, and its extent grown by half on every side.
    // Each memory pixel takes the frame's pixel under its centre; where that is judged (Safe or
    // Unsafe) the beliefs become decay * belief + (1 - decay) * observation, the first judgement
    // setting them outright; Unknown ground changes nothing, and ground off the raster is dropped.
    // A frame without a raster (no ground found) adds nothing; an offset that is not finite is an
    // InputError.
    void add(const GroundMap& frame, const Eigen::Vector2d& offset = Eigen::Vector2d::Zero());

    // The fused map in the first frame's ground coordinates, clearances computed: Safe where the
    // safe belief reaches safe_belief, Unsafe where seen and below it, Unknown where only ever
    // unknown, Outside where never seen; an obstruction where its belief reaches one half.
    const GroundMap& fused() const { return fused_; }
    int frames() const { return frames_; }
    // Per pixel of fused(): the belief that the ground there is safe (0 where never judged).
    const std::vector<float>& safeBelief() const { return safe_belief_; }
    void clear();

private:
    MemoryOptions options_;
    GroundMap fused_;
    std::vector<float> safe_belief_, obstruction_belief_;
    std::vector<std::uint8_t> seen_;  // 0 never, 1 only unknown, 2 judged
    int frames_ = 0;
};

// The memory's landing sites for the frame just added (its cells, its ground frame, the offset it
// was added with): findLandingSites on the fused map, ground coordinates and distances taken from
// that frame's origin, then placeSites on its cells. What a frame's own analysis.sites are,
// with the memory behind them. A remembered site that frame does not see has row = col = -1 and
// its centre on the ground plane.
std::vector<LandingSite> rememberedSites(const GroundMemory& memory, std::span<const CellResult> cells,
                                         const GroundFrame& frame, const Eigen::Vector2d& offset,
                                         const AnalysisOptions& options);

}  // namespace landsite
