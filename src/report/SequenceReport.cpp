#include "landsite/report/SequenceReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace landsite {
namespace {

using nlohmann::json;

// JSON has no NaN or infinity: a figure that is not finite is reported as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json optionalNumber(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

const std::vector<LandingSite>& sitesOf(const SequenceFrame& frame, bool with_memory) {
    return with_memory ? frame.sites_with : frame.sites_without;
}

json sitesJson(const std::vector<LandingSite>& sites, const Eigen::Vector2d& offset, int keep) {
    json out = json::array();
    const std::size_t n = std::min(sites.size(), static_cast<std::size_t>(std::max(keep, 0)));
    for (std::size_t k = 0; k < n; ++k) {
        const LandingSite& s = sites[k];
        const Eigen::Vector2d g = s.ground + offset;
        out.push_back({{"rank", s.rank},
                       {"ground", json::array({g.x(), g.y()})},
                       {"radius_m", number(s.radius_m())},
                       {"score", number(s.score)},
                       {"p_safe", number(s.p_safe)},
                       {"in_view", s.row >= 0}});
    }
    return out;
}

json stabilityJson(const SiteStability& s) {
    return {{"frames_with_site", s.frames_with_site},
            {"jumps", s.jumps},
            {"mean_jump_m", s.jumps ? json(s.mean_jump_m) : json(nullptr)},
            {"max_jump_m", s.jumps ? json(s.max_jump_m) : json(nullptr)},
            {"changes", s.changes}};
}

std::string describeSite(const SequenceFrame& frame, std::optional<double> jump, bool with_memory) {
    const std::optional<Eigen::Vector2d> g = chosenSite(frame, with_memory);
    if (!g) return "no site";
    char text[96];
    const LandingSite& site = sitesOf(frame, with_memory).front();
    std::snprintf(text, sizeof text, "(%+.2f, %+.2f) r %.2f%s", g->x(), g->y(), site.radius_m(),
                  site.row < 0 ? " out of view" : "");
    std::string out = text;
    if (jump) {
        std::snprintf(text, sizeof text, ", jump %.2f", *jump);
        out += text;
    }
    return out;
}

std::string describeStability(const SiteStability& s) {
    char text[160];
    if (s.jumps == 0) {
        std::snprintf(text, sizeof text, "a site in %d of %d frames, nothing to compare", s.frames_with_site,
                      s.frames);
        return text;
    }
    std::snprintf(text, sizeof text, "a site in %d of %d frames, jump mean %.3f m, max %.3f m, %d change%s of place",
                  s.frames_with_site, s.frames, s.mean_jump_m, s.max_jump_m, s.changes, s.changes == 1 ? "" : "s");
    return text;
}

}  // namespace

std::optional<Eigen::Vector2d> chosenSite(const SequenceFrame& frame, bool with_memory) {
    const std::vector<LandingSite>& sites = sitesOf(frame, with_memory);
    if (sites.empty()) return std::nullopt;
    return Eigen::Vector2d(sites.front().ground + frame.offset);
}

std::optional<double> siteJump(std::span<const SequenceFrame> frames, std::size_t k, bool with_memory) {
    if (k >= frames.size()) return std::nullopt;
    const auto now = chosenSite(frames[k], with_memory);
    if (!now) return std::nullopt;
    // Frames without a site are passed over: a site that comes back elsewhere has moved.
    for (std::size_t j = k; j-- > 0;)
        if (const auto before = chosenSite(frames[j], with_memory)) return (*now - *before).norm();
    return std::nullopt;
}

SiteStability measureStability(std::span<const SequenceFrame> frames, bool with_memory, double vehicle_radius_m) {
    SiteStability s;
    s.frames = static_cast<int>(frames.size());
    double sum = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        if (chosenSite(frames[k], with_memory)) ++s.frames_with_site;
        const std::optional<double> jump = siteJump(frames, k, with_memory);
        if (!jump) continue;
        ++s.jumps;
        sum += *jump;
        s.max_jump_m = std::max(s.max_jump_m, *jump);
        if (*jump > vehicle_radius_m) ++s.changes;
    }
    if (s.jumps) s.mean_jump_m = sum / s.jumps;
    return s;
}

json makeSequenceReport(std::span<const SequenceFrame> frames, const SequenceSettings& settings) {
    json out_frames = json::array();
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const SequenceFrame& f = frames[k];
        out_frames.push_back(
            {{"file", f.file},
             {"offset", json::array({f.offset.x(), f.offset.y()})},
             {"ground",
              {{"valid", f.ground.valid},
               {"camera_height_m", f.ground.valid ? number(f.ground.camera_height_m) : json(nullptr)},
               {"camera_tilt_deg", f.ground.valid ? number(f.ground.camera_tilt_deg) : json(nullptr)}}},
             {"sites_without", sitesJson(f.sites_without, f.offset, settings.sites_per_frame)},
             {"sites_with", sitesJson(f.sites_with, f.offset, settings.sites_per_frame)},
             {"jump_without_m", optionalNumber(siteJump(frames, k, false))},
             {"jump_with_m", optionalNumber(siteJump(frames, k, true))}});
    }
    const double radius = settings.analysis.vehicle_radius_m;
    return {{"format", kSequenceFormat},
            {"directory", settings.directory},
            {"poses", settings.poses.empty() ? json(nullptr) : json(settings.poses)},
            {"memory", {{"decay", settings.memory.decay}, {"agree_sigmas", kMemoryAgreeSigmas}}},
            {"vehicle_radius_m", radius},
            {"frames", std::move(out_frames)},
            {"summary",
             {{"frames", frames.size()},
              {"without_memory", stabilityJson(measureStability(frames, false, radius))},
              {"with_memory", stabilityJson(measureStability(frames, true, radius))}}}};
}

std::string formatSequenceFrame(std::span<const SequenceFrame> frames, std::size_t k) {
    const SequenceFrame& f = frames[k];
    char camera[96];
    if (f.ground.valid)
        std::snprintf(camera, sizeof camera, "camera %.2f m up, tilt %.1f deg", f.ground.camera_height_m,
                      f.ground.camera_tilt_deg);
    else
        std::snprintf(camera, sizeof camera, "no ground plane");
    return "frame " + std::to_string(k + 1) + " " + f.file + ": " + camera + "; without memory " +
           describeSite(f, siteJump(frames, k, false), false) + "; with memory " +
           describeSite(f, siteJump(frames, k, true), true) + "\n";
}

std::string formatSequenceSummary(std::span<const SequenceFrame> frames, const SequenceSettings& settings) {
    const double radius = settings.analysis.vehicle_radius_m;
    char head[160];
    std::snprintf(head, sizeof head,
                  "chosen site over %zu frames (ground u, v in the first frame's metres; a change is a jump over "
                  "%.2f m):\n",
                  frames.size(), radius);
    char memory[64];
    std::snprintf(memory, sizeof memory, "  with memory (decay %.2f): ", settings.memory.decay);
    return std::string(head) + "  without memory: " + describeStability(measureStability(frames, false, radius)) +
           "\n" + memory + describeStability(measureStability(frames, true, radius)) + "\n";
}

}  // namespace landsite
