#pragma once
// What `landsite analyze --sequence DIR` says about a descent (docs/descent.md): for every frame
// the landing sites without the memory (the frame's own analysis) and with it (GroundMemory.h),
// and how far the chosen site moves on the ground from one frame to the next. The JSON is
// landsite.sequence/2.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/analysis/GroundFrame.h"
#include "landsite/analysis/GroundMemory.h"
#include "landsite/analysis/LandingSites.h"

namespace landsite {

// Format 2: the memory fuses elevation maps (no belief threshold), sites carry p_safe.
inline constexpr const char* kSequenceFormat = "landsite.sequence/2";

// One frame of a descent. Sites are ranked, best first, with `ground` in the frame's own ground
// coordinates; `offset` takes them to the first frame's, where positions are compared. A site
// with row < 0 is remembered but out of this frame's view (rememberedSites).
struct SequenceFrame {
    std::string file;
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // the frame's ground origin, first frame's coordinates
    GroundFrame ground;
    std::vector<LandingSite> sites_without;  // the frame alone
    std::vector<LandingSite> sites_with;     // on the memory of every frame so far
};

// The chosen (best) site's ground position in the first frame's coordinates, or none.
std::optional<Eigen::Vector2d> chosenSite(const SequenceFrame& frame, bool with_memory);

// How far frame k's chosen site lies from the last one chosen before it (frames without a site are
// passed over): none where frame k has no site or no earlier frame had one.
std::optional<double> siteJump(std::span<const SequenceFrame> frames, std::size_t k, bool with_memory);

struct SiteStability {
    int frames = 0;
    int frames_with_site = 0;
    int jumps = 0;  // frames with a site after an earlier one with a site
    double mean_jump_m = 0, max_jump_m = 0;
    int changes = 0;  // jumps longer than the vehicle's radius: the site changed place
};
SiteStability measureStability(std::span<const SequenceFrame> frames, bool with_memory, double vehicle_radius_m);

struct SequenceSettings {
    std::string directory;
    std::string poses;  // the --poses file; empty: straight down, offsets zero
    AnalysisOptions analysis;
    MemoryOptions memory;
    int sites_per_frame = 3;  // how many of each list the report keeps
};

nlohmann::json makeSequenceReport(std::span<const SequenceFrame> frames, const SequenceSettings& settings);

// One line for frame k: its camera, the chosen site without and with the memory, and their jumps.
std::string formatSequenceFrame(std::span<const SequenceFrame> frames, std::size_t k);
// The stability of the chosen site over the whole descent, without and with the memory.
std::string formatSequenceSummary(std::span<const SequenceFrame> frames, const SequenceSettings& settings);

}  // namespace landsite
