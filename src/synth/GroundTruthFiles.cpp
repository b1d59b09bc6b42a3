#include "landsite/synth/GroundTruthFiles.h"

#include <array>
#include <string>

#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
nlohmann::json vec(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

}  // namespace

nlohmann::json truthToJson(const GroundTruth& truth) {
    using nlohmann::json;
    const SynthSpec& spec = truth.spec;
    const StereoCamera& cam = truth.camera;
    json j;
    j["schema"] = "landsite.synth-truth/1";
    j["scene"] = toString(spec.scene);
    j["seed"] = spec.seed;
    j["timestamp"] = spec.timestamp;
    j["frame"] = "camera: x right, y down the image rows, z along the optical axis; metres";
    j["camera"] = {{"width", cam.width},        {"height", cam.height},
                   {"focal_px", cam.focal_px},  {"baseline_m", cam.baseline_m},
                   {"cx", cam.cx},              {"cy", cam.cy},
                   {"hfov_deg", cam.horizontalFovDeg()}};
    j["camera_height_m"] = spec.camera_height_m;
    j["camera_pitch_deg"] = spec.camera_pitch_deg;
    j["max_depth_m"] = spec.max_depth_m;
    j["noise"] = {{"disparity_sigma_px", spec.noise_px},
                  {"dropout", spec.dropout},
                  {"low_texture_fraction", spec.low_texture_fraction},
                  {"exact_points", spec.points}};
    j["disparity_units_per_px"] = kDisparityUnitsPerPixel;
    j["point_count"] = truth.point_count;
    j["up"] = vec(truth.up);
    j["ground_normal"] = vec(truth.ground_normal);

    json legend = json::object();
    std::array<std::size_t, kSurfaceLabelCount> counts{};
    for (SurfaceLabel l : truth.labels) ++counts[static_cast<std::size_t>(l)];
    json pixels = json::object();
    for (int k = 0; k < kSurfaceLabelCount; ++k) {
        legend[std::to_string(k)] = toString(static_cast<SurfaceLabel>(k));
        pixels[toString(static_cast<SurfaceLabel>(k))] = counts[static_cast<std::size_t>(k)];
    }
    j["labels"] = legend;
    j["label_pixels"] = pixels;

    json objects = json::array();
    for (const SceneObject& o : truth.objects) {
        objects.push_back({{"id", o.id},
                           {"label", toString(o.label)},
                           {"shape", o.shape},
                           {"name", o.name},
                           {"centre", vec(o.centre)},
                           {"axes", json::array({vec(Eigen::Vector3d(o.axes.col(0))), vec(Eigen::Vector3d(o.axes.col(1))), vec(Eigen::Vector3d(o.axes.col(2)))})},
                           {"size", vec(o.size)},
                           {"top_normal", vec(o.top_normal)},
                           {"slope_deg", o.slope_deg},
                           {"height_m", o.height_m}});
    }
    j["objects"] = objects;

    json areas = json::array();
    for (const ClearArea& a : truth.clear_areas) areas.push_back({{"name", a.name}, {"min", vec(a.min)}, {"max", vec(a.max)}});
    j["clear_areas"] = areas;

    json holes = json::array();
    for (const HoleRegion& h : truth.holes)
        holes.push_back({{"u", h.u},
                         {"v", h.v},
                         {"radius", h.radius},
                         {"centre_px", json::array({h.u * cam.width, h.v * cam.height})},
                         {"radius_px", h.radius * cam.width}});
    j["holes"] = holes;
    return j;
}

std::string formatLabelPgm(const GroundTruth& truth) {
    std::string out = "P5\n" + std::to_string(truth.width()) + " " + std::to_string(truth.height()) + "\n" +
                      std::to_string(kSurfaceLabelCount - 1) + "\n";
    out.reserve(out.size() + truth.labels.size());
    for (SurfaceLabel l : truth.labels) out.push_back(static_cast<char>(l));
    return out;
}

}  // namespace landsite
