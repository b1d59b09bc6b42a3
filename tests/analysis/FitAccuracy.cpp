// Prints the tables of docs/accuracy.md, section "Plane fits under stereo noise": the slope errors
// of the tls, ols and disparity fits on synthetic pallets (all of Table 7's tilts, the thesis's
// three heights, the image centre and three places off it, both tilt directions, several seeds),
// and the slope scatter of level ground cells against least-squares theory.
//   landsite_fit_accuracy [seeds=2]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "FitSweep.h"

using namespace landsite;
using namespace landsite::acceptance;

namespace {

double percentile95(std::vector<double> v) {
    for (double& x : v) x = std::abs(x);
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(0.95 * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
    const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2;
    const double tilts[] = {0.0, 4.10, 13.07, 15.89, 21.29, 26.52};
    const double heights[] = {2.44, 2.11, 1.42};
    // Pallet centres as fractions of the half-width and half-height of the ground in view.
    struct Place {
        const char* name;
        double fx, fy;
    };
    const Place places[] = {{"centre", 0.0, 0.0}, {"right", 0.45, 0.0}, {"below", 0.0, 0.45}, {"corner", -0.4, -0.4}};
    const double yaws[] = {0.0, 90.0};

    std::array<FitErrors, 3> all;
    std::map<std::string, std::array<FitErrors, 3>> by_place_height;  // "centre 2.44"
    std::map<double, std::array<FitErrors, 3>> ground_by_height;
    std::map<double, std::array<FitErrors, 3>> by_tilt;
    int scenes = 0;
    for (const double h : heights)
        for (const Place& place : places)
            for (const double tilt : tilts)
                for (const double yaw : yaws)
                    for (int seed = 1; seed <= seeds; ++seed) {
                        FitCase fc;
                        fc.tilt_deg = tilt;
                        fc.height_m = h;
                        fc.yaw_deg = yaw;
                        fc.seed = static_cast<std::uint64_t>(seed);
                        // Half the ground in view: H (W/2) / f across, H (H_img/2) / f down.
                        fc.x_m = place.fx * h * 320.0 / 493.0;
                        fc.y_m = place.fy * h * 240.0 / 493.0;
                        const CaseErrors e = measureFits(fc);
                        char key[64];
                        std::snprintf(key, sizeof key, "%s %.2f", place.name, h);
                        for (std::size_t m = 0; m < 3; ++m) {
                            all[m].append(e.pallet[m]);
                            by_place_height[key][m].append(e.pallet[m]);
                            ground_by_height[h][m].append(e.ground[m]);
                            by_tilt[tilt][m].append(e.pallet[m]);
                        }
                        ++scenes;
                        std::fprintf(stderr, "\r%d scenes", scenes);
                    }
    std::fprintf(stderr, "\n");

    std::printf("Pallet cells at 30 x 30, %d scenes, 0.15 px disparity noise; slope error = fitted - true slope,\n"
                "normal error = angle between the fitted and the true normal (degrees).\n\n",
                scenes);
    std::printf("| fit | cells | mean slope error | RMS slope error | 95 %% abs slope error | RMS normal error |\n");
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (std::size_t m = 0; m < 3; ++m)
        std::printf("| %s | %zu | %+.3f | %.3f | %.3f | %.3f |\n", toString(kFitMethods[m]), all[m].slope_err_deg.size(),
                    mean(all[m].slope_err_deg), rms(all[m].slope_err_deg), percentile95(all[m].slope_err_deg),
                    rms(all[m].normal_err_deg));

    std::printf("\nBy pallet position and camera height: mean / RMS slope error, RMS normal error (degrees).\n\n");
    std::printf("| position, height | cells | tls | ols | disparity |\n|---|---:|---|---|---|\n");
    for (const Place& place : places)
        for (const double h : heights) {
            char key[64];
            std::snprintf(key, sizeof key, "%s %.2f", place.name, h);
            const auto& e = by_place_height[key];
            std::printf("| %s, %.2f m | %zu |", place.name, h, e[0].slope_err_deg.size());
            for (std::size_t m = 0; m < 3; ++m)
                std::printf(" %+.2f / %.2f, %.2f |", mean(e[m].slope_err_deg), rms(e[m].slope_err_deg),
                            rms(e[m].normal_err_deg));
            std::printf("\n");
        }

    std::printf("\nBy tilt, all positions and heights: mean / RMS slope error (degrees).\n\n");
    std::printf("| tilt | cells | tls | ols | disparity |\n|---:|---:|---|---|---|\n");
    for (const double tilt : tilts) {
        const auto& e = by_tilt[tilt];
        std::printf("| %.2f | %zu |", tilt, e[0].slope_err_deg.size());
        for (std::size_t m = 0; m < 3; ++m)
            std::printf(" %+.2f / %.2f |", mean(e[m].slope_err_deg), rms(e[m].slope_err_deg));
        std::printf("\n");
    }

    std::printf("\nLevel ground cells at 30 x 30: scatter of the fitted slope along image x and y against\n"
                "least-squares theory for the mean number of points per cell (degrees); cells with >= 200 points.\n\n");
    std::printf("| height | cells | points/cell | theory x | theory y | fit | sd x | sd y | mean slope | RMS slope |\n");
    std::printf("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n");
    for (const double h : heights) {
        // Only cells that no textureless blob or pallet edge thinned (>= 200 of about 230 points),
        // so that one point count fits them all.
        std::array<FitErrors, 3> e;
        for (std::size_t m = 0; m < 3; ++m) {
            const FitErrors& all_cells = ground_by_height[h][m];
            for (std::size_t k = 0; k < all_cells.points.size(); ++k) {
                if (all_cells.points[k] < 200) continue;
                e[m].slope_err_deg.push_back(all_cells.slope_err_deg[k]);
                e[m].slope_x_deg.push_back(all_cells.slope_x_deg[k]);
                e[m].slope_y_deg.push_back(all_cells.slope_y_deg[k]);
                e[m].points.push_back(all_cells.points[k]);
            }
        }
        double n = 0;
        for (int p : e[2].points) n += p;
        n /= std::max<std::size_t>(1, e[2].points.size());
        const double tx = theorySlopeSigmaDeg(h, 0.15, 0.12, 640.0 / 30, n);
        const double ty = theorySlopeSigmaDeg(h, 0.15, 0.12, 480.0 / 30, n);
        for (std::size_t m = 0; m < 3; ++m)
            std::printf("| %.2f m | %zu | %.0f | %.2f | %.2f | %s | %.2f | %.2f | %.2f | %.2f |\n", h,
                        e[m].slope_err_deg.size(), n, tx, ty, toString(kFitMethods[m]), stddev(e[m].slope_x_deg),
                        stddev(e[m].slope_y_deg), mean(e[m].slope_err_deg), rms(e[m].slope_err_deg));
    }
    return 0;
}
