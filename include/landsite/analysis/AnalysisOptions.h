#pragma once
#include <limits>
#include <string>

#include <Eigen/Core>

namespace landsite {

// How a cell's plane is fitted to its points.
enum class FitMethod {
    Tls,        // total least squares: smallest eigenvector of the centred covariance
    Ols,        // the thesis's eq. 16, z = Ax + By + C along the vertical, normal (-A, -B, 1)
    Disparity,  // 1/z = a x/z + b y/z + c: least squares in the coordinate that carries the noise
};

const char* toString(FitMethod method);
FitMethod parseFitMethod(const std::string& text);  // "tls" | "ols" | "disparity"; throws OptionsError

// Which tests make a cell safe and a place a landing site.
enum class Criteria {
    Landsite,  // every test below: slope, neighbours, roughness, steps, (kurtosis), the vehicle's disc
    // The thesis's own (chapter IV C): slope and mean neighbour angle only, with no slope
    // confidence, no roughness, step or kurtosis test; every safe cell is a place to land (no disc,
    // no obstacle margin). Kept to measure what the other tests buy (docs/accuracy.md).
    Thesis,
};
const char* toString(Criteria criteria);
Criteria parseCriteria(const std::string& text);  // "landsite" | "thesis"; throws OptionsError

// Every limit of the analysis, with the defaults documented in docs/analysis.md.
// The largest grid side: beyond it a 640 x 480 image has cells of less than a pixel.
inline constexpr int kMaxGridSide = 1000;

// The span of a limit that check() and the viewer's sliders share: the one place their ranges are
// written. Where check() allows an open range (any positive distance, any number of points from
// 4) the span is what is worth tuning in, inside what check() allows; the command line still
// takes any allowed value.
struct OptionSpan {
    double lo, hi;
};
inline constexpr OptionSpan kGridSideSpan{1, kMaxGridSide};
inline constexpr OptionSpan kMaxSlopeSpan{0.5, 90};       // check(): (0, 90] degrees
inline constexpr OptionSpan kMaxNeighborSpan{0.5, 180};   // check(): (0, 180] degrees
inline constexpr OptionSpan kMaxResidualSpan{0.001, 1.0};  // check(): any positive distance
inline constexpr OptionSpan kMinPointsSpan{4, 500};       // check(): at least 4
inline constexpr OptionSpan kSlopeConfidenceSpan{0, 5};   // check(): any finite number >= 0
inline constexpr OptionSpan kVehicleRadiusSpan{0.1, 5.0};  // check(): any positive distance
inline constexpr OptionSpan kMarginSpan{0, 2.0};            // check(): any distance >= 0
inline constexpr OptionSpan kMaxObstacleSpan{0.01, 1.0};    // check(): any positive height

struct AnalysisOptions {
    int rows = 30;  // the thesis divided every image into 30 x 30 cells
    int cols = 30;
    FitMethod fit = FitMethod::Disparity;
    double max_slope_deg = 25.0;     // eq. 18
    double max_neighbor_deg = 25.0;  // the thesis's "average adjacent"
    double max_residual_m = 0.05;    // largest roughness_m (CellMetrics.h) of a safe cell
    int min_points = 20;             // fewer points: the cell is unknown, never safe
    // A safe cell needs slope + slope_confidence * slope_sigma <= max_slope: thin data must show
    // that the cell is flat, not merely fail to show that it is steep. 0 gives the thesis's test.
    double slope_confidence = 2.0;
    Eigen::Vector3d up{0.0, 0.0, 1.0};  // the vertical in the camera frame (normalised by check())
    // --up auto: judge slopes against the normal of the ground plane estimated from the scene
    // (GroundFrame.h) instead of `up`; `up` then only seeds the first pass.
    bool up_auto = false;
    Criteria criteria = Criteria::Landsite;
    double max_step_m = 0.05;  // height difference of neighbouring planes at their shared edge
    // Eq. 19 as a test: a cell whose residuals' excess kurtosis exceeds this is unsafe. NaN: off.
    double max_kurtosis = std::numeric_limits<double>::quiet_NaN();
    // The vehicle: a landing site is a disc of vehicle_radius_m on the ground holding only safe
    // cells, with no obstruction (a cell standing more than max_obstacle_m above its neighbours or
    // its own plane) within vehicle_radius_m + margin_m of its centre.
    double vehicle_radius_m = 0.5;
    double margin_m = 0.25;
    double max_obstacle_m = 0.10;
    // The landing decision on the elevation map (ElevationMap.h, FootprintMap.h, docs/analysis.md).
    // Stereo depth noise is sigma_z = z^2 disparity_noise_px / (f B): f B from the points' own
    // z * disparity, or focal_baseline_pxm when that is > 0 (a calibration's f times B, px m).
    double disparity_noise_px = 0.15;  // SGBM with subpixel refinement; synth's noise_px
    double focal_baseline_pxm = 0;
    double confidence = 0.99;          // a site's probability of being safe must reach this
    // Under --up auto, a ground leaning more than this from the optical axis is unlikely to be
    // gravity's (a wall seen ahead): the report warns.
    double max_tilt_deg = 60.0;
    int max_sites = 10;                 // how many ranked landing sites the report keeps
    int threads = 0;                    // 0: all cores

    // Throws OptionsError naming the first value out of range; normalises `up`.
    void check();
};

}  // namespace landsite
