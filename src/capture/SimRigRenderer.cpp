#include "landsite/capture/SimRigRenderer.h"

#include <opencv2/core/utility.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

// About a pixel of the Bumblebee's 640 x 480 at the thesis's lowest heights.
constexpr double kGrainM = 0.006;

}  // namespace

SimRigRenderer::SimRigRenderer(std::vector<SceneObject> objects, std::uint64_t seed)
    : objects_(std::move(objects)), caster_(objects_), texture_(seed, kGrainM) {}

Eigen::Vector3d SimRigRenderer::colour(const synth::SceneHit& hit, const Eigen::Vector3d& eye,
                                       const Eigen::Vector3d& direction) const {
    return texture_.colour(objects_[static_cast<std::size_t>(hit.object)], eye + hit.t * direction, hit.normal);
}

cv::Mat SimRigRenderer::render(const StereoCamera& camera, const Eigen::Vector3d& eye, int supersample,
                               cv::Mat* object_ids) const {
    camera.check();
    if (supersample < 1 || supersample > 8) throw OptionsError("supersampling must be 1 to 8 rays per pixel side");
    cv::Mat image(camera.height, camera.width, CV_8UC3);
    if (object_ids) object_ids->create(camera.height, camera.width, CV_32S);
    const double step = 1.0 / supersample;
    cv::parallel_for_(cv::Range(0, camera.height), [&](const cv::Range& rows) {
        for (int i = rows.start; i < rows.end; ++i) {
            auto* out = image.ptr<cv::Vec3b>(i);
            int* ids = object_ids ? object_ids->ptr<int>(i) : nullptr;
            for (int j = 0; j < camera.width; ++j) {
                Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                for (int a = 0; a < supersample; ++a)
                    for (int b = 0; b < supersample; ++b) {
                        const double di = i - 0.5 + (a + 0.5) * step, dj = j - 0.5 + (b + 0.5) * step;
                        const Eigen::Vector3d direction = camera.ray(di, dj);
                        if (const auto hit = caster_.nearest(eye, direction)) sum += colour(*hit, eye, direction);
                    }
                sum /= supersample * supersample;
                out[j] = cv::Vec3b(cv::saturate_cast<uchar>(sum.z()), cv::saturate_cast<uchar>(sum.y()),
                                   cv::saturate_cast<uchar>(sum.x()));
                if (ids) {
                    const auto hit = caster_.nearest(eye, camera.ray(i, j));
                    ids[j] = hit ? hit->object : -1;
                }
            }
        }
    });
    return image;
}

}  // namespace landsite
