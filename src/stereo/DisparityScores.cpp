#include "landsite/stereo/DisparityScores.h"

#include <cmath>

#include "landsite/core/Error.h"

namespace landsite {

DisparityScores scoreDisparity(const cv::Mat& estimate, const cv::Mat& truth, const cv::Mat& mask,
                               const RectifiedGeometry& g) {
    if (estimate.type() != CV_32F || truth.type() != CV_32F || mask.type() != CV_8U)
        throw InputError("scoring needs float disparity maps and an 8-bit mask");
    if (estimate.size() != truth.size() || mask.size() != truth.size())
        throw InputError("the disparity map, ground truth and mask differ in size");
    long n = 0, half = 0, one = 0, two = 0, covered = 0, near = 0, with_truth = 0, wrong = 0;
    double abs_sum = 0;
    auto withinFivePercent = [&](double d, double t) {
        const double zt = g.depth(t), ze = g.depth(d);
        return ze > 0 && std::abs(ze - zt) <= 0.05 * zt;
    };
    for (int r = 0; r < truth.rows; ++r) {
        const float* e = estimate.ptr<float>(r);
        const float* t = truth.ptr<float>(r);
        const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
        for (int c = 0; c < truth.cols; ++c) {
            if (m[c] == 0 || !std::isfinite(t[c])) continue;
            const bool has = std::isfinite(e[c]);
            if (has) {
                ++with_truth;
                if (!withinFivePercent(e[c], t[c])) ++wrong;
            }
            if (m[c] != 255) continue;
            ++n;
            if (!has) {
                ++half, ++one, ++two;
                continue;
            }
            ++covered;
            const double err = std::abs(e[c] - t[c]);
            abs_sum += err;
            half += err > 0.5;
            one += err > 1.0;
            two += err > 2.0;
            near += withinFivePercent(e[c], t[c]);
        }
    }
    DisparityScores s;
    s.evaluated = static_cast<int>(n);
    if (n == 0) return s;
    s.bad_half = double(half) / n;
    s.bad_1 = double(one) / n;
    s.bad_2 = double(two) / n;
    s.mae = covered ? abs_sum / covered : 0;
    s.coverage = double(covered) / n;
    s.depth_within_5 = double(near) / n;
    s.wrong_points = with_truth ? double(wrong) / with_truth : 0;
    return s;
}

}  // namespace landsite
