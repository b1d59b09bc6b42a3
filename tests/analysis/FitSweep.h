#pragma once
// Slope errors of the three plane fits on synthetic pallets: the measurement behind the table
// "Plane fits under stereo noise" of docs/accuracy.md (tests/analysis/FitAccuracy.cpp prints it)
// and behind the fit checks of SceneAcceptance_test.cpp.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "SceneTruth.h"
#include "landsite/analysis/GridAnalysis.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite::acceptance {

inline constexpr std::array<FitMethod, 3> kFitMethods = {FitMethod::Tls, FitMethod::Ols, FitMethod::Disparity};

struct FitCase {
    double tilt_deg = 15.89;
    double height_m = 2.44;
    double x_m = 0.0, y_m = 0.0;  // the pallet's centre on the ground
    double yaw_deg = 0.0;
    std::uint64_t seed = 1;
    double noise_px = 0.15;
};

// Errors of the cells that lie wholly on one true plane, one entry per cell.
struct FitErrors {
    std::vector<double> slope_err_deg;   // fitted slope minus true slope
    std::vector<double> normal_err_deg;  // angle between the fitted and the true normal
    std::vector<double> slope_x_deg;     // flat ground only: the tilt of the fitted normal in x
    std::vector<double> slope_y_deg;     //   and in y (image rows), signed
    std::vector<int> points;

    void append(const FitErrors& o) {
        slope_err_deg.insert(slope_err_deg.end(), o.slope_err_deg.begin(), o.slope_err_deg.end());
        normal_err_deg.insert(normal_err_deg.end(), o.normal_err_deg.begin(), o.normal_err_deg.end());
        slope_x_deg.insert(slope_x_deg.end(), o.slope_x_deg.begin(), o.slope_x_deg.end());
        slope_y_deg.insert(slope_y_deg.end(), o.slope_y_deg.begin(), o.slope_y_deg.end());
        points.insert(points.end(), o.points.begin(), o.points.end());
    }
};

struct CaseErrors {
    std::array<FitErrors, 3> pallet;  // by kFitMethods
    std::array<FitErrors, 3> ground;
};

inline SynthSpec palletSpec(const FitCase& fc) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.tilt_deg = fc.tilt_deg;
    spec.camera_height_m = fc.height_m;
    spec.pallet_x_m = fc.x_m;
    spec.pallet_y_m = fc.y_m;
    spec.pallet_yaw_deg = fc.yaw_deg;
    spec.seed = fc.seed;
    spec.noise_px = fc.noise_px;
    return spec;
}

// Analyses one pallet scene with each fit at grid x grid and collects the errors of the cells
// wholly on the pallet's top and of those wholly on the ground.
inline CaseErrors measureFits(const FitCase& fc, int grid = 30) {
    const SyntheticScene s = makeScene(palletSpec(fc));
    const GroundTruth& t = s.truth;
    const SceneObject& pallet = *t.findObject(SurfaceLabel::Pallet);
    const SceneObject& ground = t.objects.front();
    CaseErrors out;
    for (std::size_t m = 0; m < kFitMethods.size(); ++m) {
        AnalysisOptions options;
        options.rows = options.cols = grid;
        options.fit = kFitMethods[m];
        const GridAnalysis a = analyzeScene(s.scene, options);
        for (const CellResult& c : a.cells) {
            if (!c.has_plane || c.points < options.min_points) continue;
            FitErrors* into = nullptr;
            const SceneObject* on = nullptr;
            if (cellWhollyOn(t, c.pixels, pallet.id, pallet.top_normal)) {
                into = &out.pallet[m];
                on = &pallet;
            } else if (cellWhollyOn(t, c.pixels, ground.id, ground.top_normal)) {
                into = &out.ground[m];
                on = &ground;
            } else {
                continue;
            }
            into->slope_err_deg.push_back(slopeOf(c.normal, t.up) - on->slope_deg);
            into->normal_err_deg.push_back(angleDeg(c.normal, on->top_normal));
            into->points.push_back(c.points);
            if (on == &ground) {
                const Eigen::Vector3d n = c.normal.z() < 0 ? Eigen::Vector3d(-c.normal) : c.normal;
                into->slope_x_deg.push_back(degrees(std::atan2(n.x(), n.z())));
                into->slope_y_deg.push_back(degrees(std::atan2(n.y(), n.z())));
            }
        }
    }
    return out;
}

inline double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
}
inline double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / v.size());
}
inline double stddev(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return v.size() < 2 ? 0.0 : std::sqrt(s / (v.size() - 1));
}

// The least-squares theory for a level cell seen straight down: sigma of the slope along one image
// axis for `n` points spread evenly over `cell_px` pixels of that axis, at height H, for disparity
// noise sigma_d: H sigma_d / (B cell_px) * sqrt(12 / n), in degrees.
inline double theorySlopeSigmaDeg(double height_m, double sigma_px, double baseline_m, double cell_px, double n) {
    return height_m * sigma_px / (baseline_m * cell_px) * degrees(std::sqrt(12.0 / n));
}

}  // namespace landsite::acceptance
