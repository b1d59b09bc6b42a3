#include "landsite/capture/SimRigFrameSource.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>

#include "landsite/core/Error.h"
#include "landsite/synth/SceneLayout.h"

namespace landsite {
namespace {

// synth's scene at one height: ground and pallet from the pallet preset, barrels and debris from
// the obstacle preset (they lie clear of the pallet's footprint).
std::vector<SceneObject> sceneObjects(const SimRigOptions& o, const StereoCamera& camera, double height) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.seed = o.seed;
    spec.width = camera.width;
    spec.height = camera.height;
    spec.focal_px = camera.focal_px;
    spec.baseline_m = o.baseline_m;
    spec.camera_height_m = height;
    spec.tilt_deg = o.tilt_deg;
    std::vector<SceneObject> objects = synth::buildLayout(spec).objects;
    if (o.clutter) {
        spec.scene = SynthSceneKind::Obstacles;
        for (const SceneObject& obj : synth::buildLayout(spec).objects)
            if (obj.label == SurfaceLabel::Barrel || obj.label == SurfaceLabel::Debris) {
                SceneObject copy = obj;
                copy.id = static_cast<int>(objects.size());
                objects.push_back(copy);
            }
    }
    return objects;
}

}  // namespace

struct SimRigFrameSource::Rendered {
    cv::Mat left, right, ids;
    std::vector<SceneObject> objects;
};

void SimRigOptions::check() const {
    if (heights.empty()) throw OptionsError("--sim-height or --descent: the sim rig needs at least one height");
    for (double h : heights)
        if (!(h > 0.2 && h < 50)) throw OptionsError("--sim-height or --descent: sim heights must be between 0.2 and 50 m");
    if (!(tilt_deg >= 0 && tilt_deg < 80)) throw OptionsError("--tilt: the pallet tilt must be 0 to 80 degrees");
    if (!(baseline_m > 0 && baseline_m < 5))
        throw OptionsError("--baseline must be more than 0 and less than 5 m, got " +
                           (std::ostringstream() << baseline_m).str());
    if (focal_px < 0) throw OptionsError("--focal: the focal length must not be negative");
    if (width < 32 || height < 32 || width > 8192 || height > 8192)
        throw OptionsError("--sim-size: the sim image must be 32 to 8192 pixels each way");
    if (!(sensor_noise >= 0 && sensor_noise < 64)) throw OptionsError("--sensor-noise must be 0 to 64 grey levels");
    if (supersample < 1 || supersample > 8) throw OptionsError("supersampling must be 1 to 8 (SimRigOptions::supersample; no flag sets it)");
}

SimRigFrameSource::SimRigFrameSource(const SimRigOptions& options) : options_(options) {
    options_.check();
    camera_ = StereoCamera::bumblebee2(options_.width, options_.height);
    if (options_.focal_px > 0) camera_.focal_px = options_.focal_px;
    camera_.baseline_m = options_.baseline_m;
    rendered_.resize(options_.heights.size());
}

SimRigFrameSource::~SimRigFrameSource() = default;

const SimRigFrameSource::Rendered& SimRigFrameSource::renderedAt(std::size_t k) {
    if (!rendered_[k]) {
        auto r = std::make_unique<Rendered>();
        r->objects = sceneObjects(options_, camera_, options_.heights[k]);
        const SimRigRenderer renderer(r->objects, options_.seed);
        r->right = renderer.render(camera_, Eigen::Vector3d::Zero(), options_.supersample, &r->ids);
        r->left = renderer.render(camera_, Eigen::Vector3d(-options_.baseline_m, 0, 0), options_.supersample);
        rendered_[k] = std::move(r);
    }
    return *rendered_[k];
}

std::optional<StereoFrame> SimRigFrameSource::next() {
    if (position_ >= options_.heights.size()) {
        if (!options_.repeat) return std::nullopt;
        position_ = 0;
    }
    const std::size_t k = position_++;
    const Rendered& r = renderedAt(k);
    StereoFrame frame;
    frame.left = r.left.clone();
    frame.right = r.right.clone();
    if (options_.sensor_noise > 0) {
        // Each camera's own noise, different every frame, drawn from a pool made once: a new
        // Gaussian draw per frame would cost more than a real camera's capture does.
        if (noise_pool_.empty()) {
            cv::RNG rng(options_.seed * 1000003 + 17);
            for (int k = 0; k < kNoisePool; ++k) {
                cv::Mat noise(camera_.height, camera_.width, CV_16SC3);
                rng.fill(noise, cv::RNG::NORMAL, 0, options_.sensor_noise);
                noise_pool_.push_back(noise);
            }
        }
        const std::size_t n = noise_pool_.size();
        const cv::Mat* noises[2] = {&noise_pool_[(2 * frame_count_) % n], &noise_pool_[(2 * frame_count_ + 1) % n]};
        cv::Mat* views[2] = {&frame.left, &frame.right};
        for (int v = 0; v < 2; ++v) {
            cv::Mat sum;
            views[v]->convertTo(sum, CV_16SC3);
            sum += *noises[v];
            sum.convertTo(*views[v], CV_8UC3);
        }
    }
    ++frame_count_;
    frame.timestamp = static_cast<std::int64_t>(std::time(nullptr));
    std::ostringstream name;
    name << "sim " << options_.heights[k] << " m";
    frame.name = name.str();

    truth_.height_m = options_.heights[k];
    truth_.camera = camera_;
    truth_.objects = r.objects;
    truth_.object_ids = r.ids;
    return frame;
}

std::string SimRigFrameSource::describe() const {
    std::ostringstream s;
    s << "sim rig " << camera_.width << "x" << camera_.height << ", f " << camera_.focal_px << " px, baseline "
      << options_.baseline_m << " m, pallet " << options_.tilt_deg << " deg, heights";
    for (double h : options_.heights) s << " " << h;
    s << " m";
    return s.str();
}

std::optional<StereoCalibration> SimRigFrameSource::calibration() const {
    StereoCalibration c;
    c.source = "sim rig";
    c.image_size = cv::Size(camera_.width, camera_.height);
    const double f = camera_.focal_px;
    c.P1 = (cv::Mat_<double>(3, 4) << f, 0, camera_.cx, 0, 0, f, camera_.cy, 0, 0, 0, 1, 0);
    c.P2 = (cv::Mat_<double>(3, 4) << f, 0, camera_.cx, -f * camera_.baseline_m, 0, f, camera_.cy, 0, 0, 0, 1, 0);
    c.Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -camera_.cx, 0, 1, 0, -camera_.cy, 0, 0, 0, f, 0, 0,
           1.0 / camera_.baseline_m, 0);
    // The search range the nearest ground needs, with room for what stands on it.
    const double nearest = *std::min_element(options_.heights.begin(), options_.heights.end()) * 0.5;
    c.num_disparities = static_cast<int>(std::ceil(f * camera_.baseline_m / nearest));
    return c;
}

}  // namespace landsite
