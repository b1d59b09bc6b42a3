#include "landsite/analysis/GroundMemory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

enum Seen : std::uint8_t { kNever = 0, kOnlyUnknown = 1, kJudged = 2 };

// An exponential memory: the first judgement sets it, later ones move it by (1 - decay).
float remember(float memory, float observed, bool first, double decay) {
    if (first) return observed;
    return static_cast<float>(decay * memory + (1.0 - decay) * observed);
}

// A pixel coordinate clamped to [lo, hi] before it becomes an int: a frame far off the raster
// must not overflow the cast.
int clampedPixel(double p, int lo, int hi) { return static_cast<int>(std::clamp(p, double(lo), double(hi))); }

std::string formatNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

}  // namespace

void MemoryOptions::check() const {
    if (!(decay >= 0.0 && decay < 1.0))
        throw OptionsError("--memory-decay must be at least 0 and below 1 (the weight of the memory), got " +
                           formatNumber(decay));
    if (!(safe_belief > 0.0 && safe_belief <= 1.0))
        throw OptionsError("--memory-threshold must be above 0 and at most 1, got " + formatNumber(safe_belief));
}

GroundMemory::GroundMemory(MemoryOptions options) : options_(options) { options_.check(); }

void GroundMemory::clear() {
    fused_ = GroundMap{};
    safe_belief_.clear();
    obstruction_belief_.clear();
    seen_.clear();
    frames_ = 0;
}

void GroundMemory::add(const GroundMap& frame, const Eigen::Vector2d& offset) {
    // A frame without a ground frame has no raster: nothing on the ground to remember.
    if (frame.width <= 0 || frame.height <= 0 || !(frame.resolution_m > 0)) return;
    if (!offset.allFinite()) throw InputError("a frame's ground offset must be finite");

    if (frames_ == 0) {
        // Room for half the first view again on every side: a descent sees less and less of it,
        // a drifting camera may see beyond it.
        const int margin_x = (frame.width + 1) / 2, margin_y = (frame.height + 1) / 2;
        fused_ = GroundMap{};
        fused_.resolution_m = frame.resolution_m;
        fused_.origin = frame.origin + offset - frame.resolution_m * Eigen::Vector2d(margin_x, margin_y);
        fused_.resize(frame.width + 2 * margin_x, frame.height + 2 * margin_y);
        safe_belief_.assign(fused_.size(), 0.0f);
        obstruction_belief_.assign(fused_.size(), 0.0f);
        seen_.assign(fused_.size(), kNever);
    }

    // The memory's cell layer names this frame's cells (placeSites reads it with this frame's
    // cells), so what this frame does not see has none.
    std::fill(fused_.cell.begin(), fused_.cell.end(), -1);
    fused_.grid_cols = frame.grid_cols;

    // Only the memory's pixels whose centres can fall on the frame's raster are visited: each takes
    // the frame's pixel under its centre.
    const double res = fused_.resolution_m;
    const Eigen::Vector2d frame_lo = frame.origin + offset - Eigen::Vector2d::Constant(0.5 * frame.resolution_m);
    const Eigen::Vector2d frame_hi =
        frame_lo + frame.resolution_m * Eigen::Vector2d(frame.width, frame.height);
    const int x0 = clampedPixel(std::floor((frame_lo.x() - fused_.origin.x()) / res), 0, fused_.width);
    const int y0 = clampedPixel(std::floor((frame_lo.y() - fused_.origin.y()) / res), 0, fused_.height);
    const int x1 = clampedPixel(std::ceil((frame_hi.x() - fused_.origin.x()) / res), -1, fused_.width - 1);
    const int y1 = clampedPixel(std::ceil((frame_hi.y() - fused_.origin.y()) / res), -1, fused_.height - 1);
    const double decay = options_.decay;

    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const std::ptrdiff_t j = frame.indexAt(fused_.centre(x, y) - offset);
            if (j < 0) continue;
            const GroundState observed = frame.state[j];
            if (observed == GroundState::Outside) continue;
            const std::size_t i = fused_.index(x, y);
            fused_.cell[i] = frame.cell[j];
            if (observed == GroundState::Unknown) {
                // Unknown ground says nothing for or against what was judged before.
                seen_[i] = std::max<std::uint8_t>(seen_[i], kOnlyUnknown);
                continue;
            }
            const bool first = seen_[i] != kJudged;
            seen_[i] = kJudged;
            safe_belief_[i] = remember(safe_belief_[i], observed == GroundState::Safe ? 1.0f : 0.0f, first, decay);
            obstruction_belief_[i] = remember(obstruction_belief_[i], frame.obstruction[j] ? 1.0f : 0.0f, first, decay);
            fused_.slope_deg[i] = remember(fused_.slope_deg[i], frame.slope_deg[j], first, decay);
            fused_.roughness_m[i] = remember(fused_.roughness_m[i], frame.roughness_m[j], first, decay);
        }

    const auto threshold = static_cast<float>(options_.safe_belief);
    for (std::size_t i = 0; i < fused_.size(); ++i) {
        switch (seen_[i]) {
            case kNever: fused_.state[i] = GroundState::Outside; break;
            case kOnlyUnknown: fused_.state[i] = GroundState::Unknown; break;
            default: fused_.state[i] = safe_belief_[i] >= threshold ? GroundState::Safe : GroundState::Unsafe;
        }
        fused_.obstruction[i] = seen_[i] == kJudged && obstruction_belief_[i] >= 0.5f;
    }
    computeClearances(fused_);
    ++frames_;
}

std::vector<LandingSite> rememberedSites(const GroundMemory& memory, std::span<const CellResult> cells,
                                         const GroundFrame& frame, const Eigen::Vector2d& offset,
                                         const AnalysisOptions& options) {
    if (memory.frames() == 0) return {};
    // The memory seen from this frame: the same raster with its origin in this frame's ground
    // coordinates, so that sites, their distances and "below_vehicle" refer to this camera.
    GroundMap seen_from_frame = memory.fused();
    seen_from_frame.origin -= offset;
    std::vector<LandingSite> sites = findLandingSites(seen_from_frame, options);
    // A remembered site this frame no longer sees has no cell of its: it is placed on the ground plane.
    for (LandingSite& site : sites) {
        const std::ptrdiff_t k = seen_from_frame.indexAt(site.ground);
        if (k < 0 || seen_from_frame.cell[k] < 0) site.row = site.col = -1;
    }
    placeSites(sites, cells, frame);
    return sites;
}

}  // namespace landsite
