#include "landsite/analysis/GroundMemory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "landsite/analysis/FootprintMap.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

constexpr int kMaxSide = 2048;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A cell coordinate clamped to [lo, hi] before it becomes an int: a frame far off the raster
// must not overflow the cast.
int clampedCell(double p, int lo, int hi) { return static_cast<int>(std::clamp(p, double(lo), double(hi))); }

std::string formatNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// An empty map of w x h cells: every layer sized, nothing known.
void resetMap(ElevationMap& map, int w, int h) {
    map.width = w;
    map.height = h;
    const std::size_t n = map.size();
    map.count.assign(n, 0);
    for (std::vector<float>* layer : {&map.mean_m, &map.mean_sigma_m, &map.point_sigma_m, &map.spread_m, &map.min_m,
                                      &map.max_m, &map.second_m})
        layer->assign(n, kNaN);
    map.filled.assign(n, 0);
    map.in_view.assign(n, 1);  // every cell the memory knows was seen whole
}

// Memory cell i takes everything frame cell j holds.
void copyCell(ElevationMap& to, std::size_t i, const ElevationMap& from, std::size_t j) {
    to.count[i] = from.count[j];
    to.mean_m[i] = from.mean_m[j];
    to.mean_sigma_m[i] = from.mean_sigma_m[j];
    to.point_sigma_m[i] = from.point_sigma_m[j];
    to.spread_m[i] = from.spread_m[j];
    to.min_m[i] = from.min_m[j];
    to.max_m[i] = from.max_m[j];
    to.second_m[i] = from.second_m[j];
    to.filled[i] = from.filled[j];
}

}  // namespace

void MemoryOptions::check() const {
    if (!(decay >= 0.0 && decay < 1.0))
        throw OptionsError("--memory-decay must be at least 0 and below 1 (the weight of the memory), got " +
                           formatNumber(decay));
}

GroundMemory::GroundMemory(MemoryOptions options) : options_(options) { options_.check(); }

void GroundMemory::clear() {
    fused_ = ElevationMap{};
    frame_counts_.clear();
    frames_ = 0;
}

void GroundMemory::add(const ElevationMap& frame, const Eigen::Vector2d& offset) {
    // A frame without a ground frame has no map: nothing on the ground to remember.
    if (frame.width <= 0 || frame.height <= 0 || !(frame.resolution_m > 0)) return;
    if (!offset.allFinite()) throw InputError("a frame's ground offset must be finite");
    if (frames_ > 0 && std::abs(frame.resolution_m - fused_.resolution_m) > 1e-9 * fused_.resolution_m)
        throw InputError("a frame's elevation map has cells of " + formatNumber(frame.resolution_m) +
                         " m, the memory's " + formatNumber(fused_.resolution_m) + " m (the vehicle changed)");
    const double res = frame.resolution_m;

    if (frames_ == 0) {
        // Room for half the first view again on every side: a descent sees less and less of it,
        // a drifting camera may see beyond it.
        const int margin_x = std::min((frame.width + 1) / 2, std::max(0, (kMaxSide - frame.width) / 2));
        const int margin_y = std::min((frame.height + 1) / 2, std::max(0, (kMaxSide - frame.height) / 2));
        fused_ = ElevationMap{};
        fused_.resolution_m = res;
        fused_.origin = frame.origin + offset - res * Eigen::Vector2d(margin_x, margin_y);
        resetMap(fused_, frame.width + 2 * margin_x, frame.height + 2 * margin_y);
        frame_counts_.assign(fused_.size(), 0);
    }
    fused_.noise = frame.noise;

    // Only the memory's cells whose centres can fall on the frame's map are visited.
    const Eigen::Vector2d frame_lo = frame.origin + offset - Eigen::Vector2d::Constant(0.5 * res);
    const Eigen::Vector2d frame_hi = frame_lo + res * Eigen::Vector2d(frame.width, frame.height);
    const int x0 = clampedCell(std::floor((frame_lo.x() - fused_.origin.x()) / res), 0, fused_.width);
    const int y0 = clampedCell(std::floor((frame_lo.y() - fused_.origin.y()) / res), 0, fused_.height);
    const int x1 = clampedCell(std::ceil((frame_hi.x() - fused_.origin.x()) / res), -1, fused_.width - 1);
    const int y1 = clampedCell(std::ceil((frame_hi.y() - fused_.origin.y()) / res), -1, fused_.height - 1);
    const double decay = options_.decay;

    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const std::ptrdiff_t at = frame.indexAt(fused_.centre(x, y) - offset);
            if (at < 0) continue;
            const std::size_t j = static_cast<std::size_t>(at), i = fused_.index(x, y);
            // Unknown ground, and ground the view's edge cuts, say nothing for or against what was seen.
            if (!frame.known(j) || !frame.in_view[j]) continue;
            const bool remembered = fused_.known(i);
            if (frame.count[j] == 0) {
                // A filled gap is a guess from the neighbours: it stands in only for nothing.
                if (!remembered) {
                    copyCell(fused_, i, frame, j);
                    frame_counts_[i] = 0;
                }
                continue;
            }
            const double m_old = fused_.mean_m[i], s_old = fused_.mean_sigma_m[i];
            const double m_new = frame.mean_m[j], s_new = frame.mean_sigma_m[j];
            const bool agree = remembered && fused_.count[i] > 0 && s_old > 0 && s_new > 0 &&
                               std::abs(m_new - m_old) <= kMemoryAgreeSigmas * std::hypot(s_old, s_new);
            const double mean = m_new, sigma = s_new;
            copyCell(fused_, i, frame, j);
            if (agree && decay > 0) {
                const double w_old = decay / (s_old * s_old), w_new = 1.0 / (sigma * sigma);
                fused_.mean_m[i] = static_cast<float>((w_old * m_old + w_new * mean) / (w_old + w_new));
                fused_.mean_sigma_m[i] = static_cast<float>(1.0 / std::sqrt(w_old + w_new));
                frame_counts_[i] = static_cast<std::uint16_t>(std::min<int>(frame_counts_[i] + 1, 65535));
            } else {
                frame_counts_[i] = 1;
            }
        }
    ++frames_;
}

std::vector<LandingSite> rememberedSites(const GroundMemory& memory, const GridAnalysis& frame,
                                         const Eigen::Vector2d& offset) {
    std::vector<LandingSite> sites;
    if (memory.frames() == 0 || memory.fused().width <= 0 || frame.options.criteria != Criteria::Landsite ||
        !frame.ground.valid)
        return sites;
    // The memory seen from this frame: the same map with its origin in this frame's ground
    // coordinates, so that sites, their distances and "below_vehicle" refer to this camera.
    ElevationMap seen_from_frame = memory.fused();
    seen_from_frame.origin -= offset;
    const FootprintMap footprints = evaluateFootprints(seen_from_frame, frame.options);
    findMapSites(seen_from_frame, footprints, frame.ground, frame.options, sites);
    locateSites(sites, frame.camera, frame.binning);
    return sites;
}

}  // namespace landsite
