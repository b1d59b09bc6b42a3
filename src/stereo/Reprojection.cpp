#include "landsite/stereo/Reprojection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {

Image toSceneImage(const cv::Mat& input) {
    if (input.empty()) return {};
    cv::Mat rgb;
    switch (input.channels()) {
        case 1: cv::cvtColor(input, rgb, cv::COLOR_GRAY2RGB); break;
        case 3: cv::cvtColor(input, rgb, cv::COLOR_BGR2RGB); break;
        case 4: cv::cvtColor(input, rgb, cv::COLOR_BGRA2RGB); break;
        default: throw InputError("image has " + std::to_string(input.channels()) + " channels");
    }
    const bool wide = rgb.depth() == CV_16U;
    if (!wide && rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U);
    Image image(rgb.cols, rgb.rows, wide ? 65535 : 255);
    for (int r = 0; r < rgb.rows; ++r) {
        std::uint16_t* out = image.rgb.data() + image.sampleIndex(r, 0);
        if (wide) {
            const auto* in = rgb.ptr<std::uint16_t>(r);
            std::copy(in, in + 3 * rgb.cols, out);
        } else {
            const auto* in = rgb.ptr<std::uint8_t>(r);
            std::copy(in, in + 3 * rgb.cols, out);
        }
    }
    return image;
}

Scene reprojectDisparity(const cv::Mat& disparity, const cv::Mat& reference_image, const RectifiedGeometry& g,
                         ReferenceView reference, double max_depth, std::int64_t timestamp,
                         ReprojectionCounts* counts) {
    if (disparity.type() != CV_32F) throw InputError("disparity map must be CV_32F");
    if (disparity.size() != reference_image.size())
        throw InputError("disparity map and reference image differ in size");
    Scene scene;
    scene.timestamp = timestamp;
    scene.image = toSceneImage(reference_image);

    const double cx = reference == ReferenceView::Left ? g.cx_left : g.cx_right;
    const double doffs = g.cx_right - g.cx_left;
    const double fb = g.f * g.baseline;
    const double inv_f = 1.0 / g.f;
    const std::size_t matched = static_cast<std::size_t>(cv::countNonZero(disparity == disparity));
    scene.points.reserve(matched);
    std::size_t at_infinity = 0, beyond = 0;
    double nearest_beyond = std::numeric_limits<double>::infinity();
    for (int i = 0; i < disparity.rows; ++i) {
        const float* row = disparity.ptr<float>(i);
        for (int j = 0; j < disparity.cols; ++j) {
            const float d = row[j];
            if (std::isnan(d)) continue;
            const double w = d + doffs;
            if (w <= 0) {  // at or beyond infinity
                ++at_infinity;
                continue;
            }
            const double z = fb / w;
            if (z > max_depth) {
                ++beyond;
                nearest_beyond = std::min(nearest_beyond, z);
                continue;
            }
            Point p;
            p.x = static_cast<float>((j - cx) * z * inv_f);
            p.y = static_cast<float>((i - g.cy) * z * inv_f);
            p.z = static_cast<float>(z);
            const std::size_t k = scene.image.sampleIndex(i, j);
            p.r = scene.image.rgb[k];
            p.g = scene.image.rgb[k + 1];
            p.b = scene.image.rgb[k + 2];
            p.i = i;
            p.j = j;
            p.d = static_cast<std::int32_t>(std::lround(w * kPointDisparityUnits));
            scene.points.push_back(p);
        }
    }
    if (counts) *counts = {matched, at_infinity, beyond, beyond > 0 ? nearest_beyond : 0.0};
    return scene;
}

}  // namespace landsite
