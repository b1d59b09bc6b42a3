#include "landsite/report/Overlay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "landsite/analysis/LandingSites.h"
#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/ImageCodec.h"

namespace landsite {
namespace {

}  // namespace

Rgb8Image makeOverlay(const Scene& scene, const GridAnalysis& analysis, const OverlayStyle& style) {
    if (scene.image.empty()) throw InputError("the scene has no image to draw the overlay on");
    // One conversion to 8 bits, drawn on in place (the colours below are RGB: nothing goes
    // through OpenCV's BGR files), then encoded as it is.
    Rgb8Image out{scene.image.width, scene.image.height, scene.image.toRgb8()};
    cv::Mat canvas(out.height, out.width, CV_8UC3, out.rgb.data());
    // The viewer's safe colour (Okabe and Ito's blue, kSafeColor in render/ColorMap.h), so that the
    // report's boxes and the viewer's legend say safe in one colour.
    const cv::Scalar blue(0, 114, 178);
    if (style.box_safe) {
        for (const CellResult& cell : analysis.cells) {
            if (cell.verdict != Verdict::Safe) continue;
            const auto& p = cell.pixels;
            // Inset by one pixel so that neighbouring safe cells show as separate boxes, as in
            // the thesis's Figure 25.
            cv::rectangle(canvas, cv::Point(p.x0 + 1, p.y0 + 1), cv::Point(p.x1 - 2, p.y1 - 2), blue, 1);
        }
    }
    const int marked = std::min<int>(style.top_sites, static_cast<int>(analysis.sites.size()));
    const cv::Scalar marker(255, 215, 0);  // amber: visible on grass, wood and on the blue boxes
    const double font_scale = std::max(0.4, canvas.cols / 1600.0);
    for (int k = 0; k < marked; ++k) {
        const LandingSite& site = analysis.sites[k];
        const auto& p = analysis.cell(site.row, site.col).pixels;
        const int w = p.x1 - p.x0;
        // The vehicle's disc as the camera sees it: an ellipse on tilted ground.
        std::vector<cv::Point> outline;
        if (analysis.camera.valid && analysis.ground.valid)
            for (const Eigen::Vector3d& point : siteRing(site, analysis.options.vehicle_radius_m, analysis.ground))
                if (const auto pixel = analysis.camera.project(point))
                    outline.emplace_back(static_cast<int>(std::lround(pixel->y())), static_cast<int>(std::lround(pixel->x())));
        cv::Point centre((p.x0 + p.x1) / 2, (p.y0 + p.y1) / 2);
        if (analysis.camera.valid)
            if (const auto pixel = analysis.camera.project(site.centroid))
                centre = cv::Point(static_cast<int>(std::lround(pixel->y())), static_cast<int>(std::lround(pixel->x())));
        if (outline.size() > 2) cv::polylines(canvas, outline, true, marker, 2, cv::LINE_AA);
        cv::drawMarker(canvas, centre, marker, cv::MARKER_CROSS, std::max(6, w / 2), 2);
        cv::Point a = centre + cv::Point(4, -4);
        const std::string label = std::to_string(site.rank);
        cv::putText(canvas, label, a, cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
        cv::putText(canvas, label, a, cv::FONT_HERSHEY_SIMPLEX, font_scale, marker, 1, cv::LINE_AA);
    }
    return out;
}

std::string overlayPng(const Rgb8Image& image, const std::string& name) {
    if (image.empty()) throw InputError(name + ": nothing to write (empty image)");
    return encodePng(image.rgb.data(), image.width, image.height, 3);
}

std::string overlayPpm(const Rgb8Image& image, const std::string& name) {
    if (image.empty()) throw InputError(name + ": nothing to write (empty image)");
    std::string bytes = "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    bytes.append(reinterpret_cast<const char*>(image.rgb.data()), image.rgb.size());
    return bytes;
}

}  // namespace landsite
