#include "landsite/analysis/AnalysisOptions.h"

#include <cmath>
#include <sstream>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

[[noreturn]] void fail(const std::string& flag, const std::string& rule, double got) {
    std::ostringstream message;
    message << flag << " must be " << rule << ", got " << got;
    throw OptionsError(message.str());
}

}  // namespace

const char* toString(FitMethod method) {
    switch (method) {
        case FitMethod::Tls: return "tls";
        case FitMethod::Ols: return "ols";
        case FitMethod::Disparity: return "disparity";
    }
    return "unknown";
}

FitMethod parseFitMethod(const std::string& text) {
    if (text == "tls") return FitMethod::Tls;
    if (text == "ols") return FitMethod::Ols;
    if (text == "disparity") return FitMethod::Disparity;
    throw OptionsError("--fit must be tls, ols or disparity, got '" + text + "'");
}

const char* toString(Criteria criteria) {
    switch (criteria) {
        case Criteria::Landsite: return "landsite";
        case Criteria::Thesis: return "thesis";
    }
    return "unknown";
}

Criteria parseCriteria(const std::string& text) {
    if (text == "landsite") return Criteria::Landsite;
    if (text == "thesis") return Criteria::Thesis;
    throw OptionsError("--criteria must be landsite or thesis, got '" + text + "'");
}

void AnalysisOptions::check() {
    if (rows < 1 || rows > kMaxGridSide || cols < 1 || cols > kMaxGridSide) {
        throw OptionsError("--grid must have rows and columns in 1..1000, got " + std::to_string(rows) +
                           "x" + std::to_string(cols));
    }
    // Written as !(x > 0) so that NaN fails too.
    if (!(max_slope_deg > 0 && max_slope_deg <= kMaxSlopeSpan.hi)) fail("--max-slope", "in (0, 90] degrees", max_slope_deg);
    if (!(max_neighbor_deg > 0 && max_neighbor_deg <= kMaxNeighborSpan.hi))
        fail("--max-neighbor", "in (0, 180] degrees", max_neighbor_deg);
    if (!(max_residual_m > 0 && std::isfinite(max_residual_m)))
        fail("--max-residual", "a positive distance in metres", max_residual_m);
    if (min_points < kMinPointsSpan.lo) fail("--min-points", "at least 4 (a plane and its scatter need 4 points)", min_points);
    if (!(slope_confidence >= 0 && std::isfinite(slope_confidence)))
        fail("--slope-confidence", "a finite number >= 0", slope_confidence);
    if (threads < 0) fail("--threads", ">= 0 (0: all cores)", threads);
    if (max_sites < 0) fail("--max-sites", ">= 0", max_sites);
    if (!(max_step_m > 0 && std::isfinite(max_step_m))) fail("--max-step", "a positive height in metres", max_step_m);
    if (!std::isnan(max_kurtosis) && !std::isfinite(max_kurtosis))
        fail("--max-kurtosis", "a finite number (or off)", max_kurtosis);
    if (!(vehicle_radius_m > 0 && std::isfinite(vehicle_radius_m)))
        fail("--vehicle-radius", "a positive distance in metres", vehicle_radius_m);
    if (!(margin_m >= 0 && std::isfinite(margin_m))) fail("--margin", "a distance >= 0 in metres", margin_m);
    if (!(max_obstacle_m > 0 && std::isfinite(max_obstacle_m)))
        fail("--max-obstacle", "a positive height in metres", max_obstacle_m);
    if (!(disparity_noise_px > 0 && std::isfinite(disparity_noise_px)))
        fail("--disparity-noise", "a positive number of pixels", disparity_noise_px);
    if (!(focal_baseline_pxm >= 0 && std::isfinite(focal_baseline_pxm)))
        fail("--focal-baseline", ">= 0 pixel metres (0: from the points' disparities)", focal_baseline_pxm);
    if (!(confidence > 0 && confidence < 1)) fail("--confidence", "a probability in (0, 1)", confidence);
    if (!(max_tilt_deg > 0 && max_tilt_deg <= 90)) fail("--max-tilt", "in (0, 90] degrees", max_tilt_deg);
    const double length = up.norm();
    if (!(length > 0 && std::isfinite(length))) {
        std::ostringstream message;
        message << "--up must be a non-zero finite vector, got " << up.x() << "," << up.y() << "," << up.z();
        throw OptionsError(message.str());
    }
    up /= length;
}

}  // namespace landsite
