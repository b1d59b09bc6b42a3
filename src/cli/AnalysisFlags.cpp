#include "AnalysisFlags.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "landsite/core/Error.h"
#include "landsite/io/VerticalFile.h"

namespace landsite::cli {

std::vector<double> parseNumbers(const std::string& text, const std::string& flag, std::size_t count) {
    std::vector<double> values;
    const char* p = text.data();
    const char* end = text.data() + text.size();
    while (p < end) {
        while (p < end && (*p == ',' || *p == ' ')) ++p;
        if (p == end) break;
        double v = 0;
        const auto [next, ec] = std::from_chars(p, end, v);
        if (ec != std::errc()) throw OptionsError(flag + ": '" + text + "' is not a list of numbers");
        // "nan" once meant "off" for --max-kurtosis without a word: no flag takes a non-number.
        if (!std::isfinite(v)) throw OptionsError(flag + ": '" + text + "' holds a number that is not finite");
        values.push_back(v);
        p = next;
    }
    if (count == 0 && values.empty()) throw OptionsError(flag + ": expected numbers, got '" + text + "'");
    if (count != 0 && values.size() != count)
        throw OptionsError(flag + ": expected " + std::to_string(count) + " numbers, got '" + text + "'");
    return values;
}

std::pair<int, int> parseIntPair(const std::string& text, const std::string& flag, const std::string& separators,
                                 long long lo, long long hi, const std::string& form) {
    const auto fail = [&] { return OptionsError(flag + ": expected " + form + ", got '" + text + "'"); };
    const char* p = text.data();
    const char* end = p + text.size();
    long long a = 0, b = 0;
    auto [after_a, ec_a] = std::from_chars(p, end, a);
    if (ec_a != std::errc() || after_a == end || separators.find(*after_a) == std::string::npos) throw fail();
    auto [after_b, ec_b] = std::from_chars(after_a + 1, end, b);
    if (ec_b != std::errc() || after_b != end) throw fail();  // out of range, or more after it
    if (a < lo || a > hi || b < lo || b > hi)
        throw OptionsError(flag + ": each of the two numbers must be " + std::to_string(lo) + " to " + std::to_string(hi) +
                           ", got '" + text + "'");
    return {static_cast<int>(a), static_cast<int>(b)};
}

std::pair<int, int> parseGrid(const std::string& text, const std::string& flag) {
    return parseIntPair(text, flag, "xX, ", 1, kMaxGridSide, "ROWSxCOLS such as 30x30");
}

AnalysisOptions AnalysisFlags::forDataSet(AnalysisOptions options, const std::string& data_set) const {
    if (!upFromSidecar()) return options;
    options.up = readVerticalFile(verticalFileFor(data_set));
    options.check();
    return options;
}

void AnalysisFlags::refuseSidecar(const std::string& command) const {
    if (upFromSidecar())
        throw OptionsError("--up sidecar reads each data set's .up file; " + command +
                           " has none: give --up x,y,z or --up auto");
}

AnalysisOptions AnalysisFlags::resolve() const {
    AnalysisOptions o = options;
    std::tie(o.rows, o.cols) = parseGrid(grid);
    if (!fit.empty()) o.fit = parseFitMethod(fit);
    if (up == "auto") {
        o.up_auto = true;
    } else if (upFromSidecar()) {
        o.up_auto = false;  // each data set's own, by forDataSet
    } else {
        const auto u = parseNumbers(up, "--up", 3);
        o.up = Eigen::Vector3d(u[0], u[1], u[2]);
        o.up_auto = false;
    }
    if (!criteria.empty()) o.criteria = parseCriteria(criteria);
    if (max_kurtosis == "off") {
        o.max_kurtosis = std::numeric_limits<double>::quiet_NaN();
    } else {
        o.max_kurtosis = parseNumbers(max_kurtosis, "--max-kurtosis", 1)[0];
    }
    o.check();
    return o;
}

AnalysisOptions AnalysisFlags::resolveFor(MatcherKind matcher) const {
    AnalysisOptions o = resolve();
    if (!disparity_noise || disparity_noise->count() == 0) o.disparity_noise_px = disparityNoisePx(matcher);
    return o;
}

void addAnalysisFlags(CLI::App* command, AnalysisFlags& f) {
    AnalysisOptions& o = f.options;
    command->add_option("--grid", f.grid, "cells as ROWSxCOLS")->capture_default_str();
    command->add_option("--fit", f.fit, "plane fit: disparity, tls or ols (the thesis's eq. 16)")
        ->default_str(toString(o.fit));
    command->add_option("--max-slope", o.max_slope_deg, "largest safe slope, degrees")->capture_default_str();
    command->add_option("--max-neighbor", o.max_neighbor_deg, "largest mean angle to neighbouring planes, degrees")
        ->capture_default_str();
    command->add_option("--max-residual", o.max_residual_m, "largest point-to-plane distance (3x3-pixel mean) in a safe cell, m")
        ->capture_default_str();
    command->add_option("--min-points", o.min_points, "fewer points make a cell unknown")->capture_default_str();
    command->add_option("--slope-confidence", o.slope_confidence,
                        "a safe cell needs slope + k * slope_sigma <= max-slope; 0 is the thesis's test")
        ->capture_default_str();
    command->add_option("--up", f.up,
                        "the vertical in the camera frame, x,y,z; auto: the normal of the ground plane found in the "
                        "scene; sidecar: each data set's SCENE.up file (an IMU's or a pose's)")
        ->capture_default_str();
    command->add_option("--criteria", f.criteria, "landsite (every test and the vehicle's disc) or thesis (slope and neighbours only)")
        ->default_str(toString(o.criteria));
    command->add_option("--max-step", o.max_step_m, "largest height difference between neighbouring planes at their edge, m")
        ->capture_default_str();
    command->add_option("--max-kurtosis", f.max_kurtosis, "largest residual excess kurtosis (eq. 19) of a safe cell, or off")
        ->capture_default_str();
    command->add_option("--vehicle-radius", o.vehicle_radius_m, "radius of the disc a landing site must hold, m")
        ->capture_default_str();
    command->add_option("--margin", o.margin_m, "clearance beyond the vehicle's disc that must hold no obstruction, m")
        ->capture_default_str();
    command->add_option("--max-obstacle", o.max_obstacle_m, "an obstruction stands higher than this above its surroundings, m")
        ->capture_default_str();
    f.disparity_noise = command
                            ->add_option("--disparity-noise", o.disparity_noise_px,
                                         "sigma of the matcher's disparity, pixels: depth noise is z^2 sigma / (f B) "
                                         "(scenes from capture and view: the matcher's, SGBM 0.3, BM 0.5)")
                            ->capture_default_str();
    command->add_option("--focal-baseline", o.focal_baseline_pxm,
                        "f times B of the stereo camera, pixel metres, for points without disparities (0: the thesis's camera)")
        ->capture_default_str();
    command->add_option("--confidence", o.confidence, "a landing site's probability of being safe must reach this")
        ->capture_default_str();
    command->add_option("--max-tilt", o.max_tilt_deg,
                        "under --up auto, warn when the ground found leans more than this from the optical axis, degrees")
        ->capture_default_str();
    command->add_option("--max-sites", o.max_sites, "ranked landing sites to report")->capture_default_str();
    command->add_option("--threads", o.threads, "worker threads, 0 for all cores")->capture_default_str();
}

}  // namespace landsite::cli
