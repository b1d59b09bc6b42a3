#include "landsite/evaluation/RigTruth.h"

#include "landsite/synth/SceneCaster.h"

namespace landsite {

GroundTruth groundTruthOfRig(const SimRigTruth& rig, double pallet_tilt_deg, double max_depth_m) {
    GroundTruth t;
    t.camera = rig.camera;
    t.spec.scene = SynthSceneKind::Pallet;
    t.spec.width = rig.camera.width;
    t.spec.height = rig.camera.height;
    t.spec.focal_px = rig.camera.focal_px;
    t.spec.baseline_m = rig.camera.baseline_m;
    t.spec.camera_height_m = rig.height_m;
    t.spec.max_depth_m = max_depth_m;
    t.spec.tilt_deg = pallet_tilt_deg;
    t.up = rig.up;
    t.objects = rig.objects;
    t.ground_normal = t.objects.empty() ? rig.up : t.objects.front().top_normal;

    const std::size_t n = static_cast<std::size_t>(t.width()) * t.height();
    t.labels.assign(n, SurfaceLabel::None);
    t.object_ids.assign(n, -1);
    t.depth.assign(n, 0.0f);
    t.normals.assign(n, Eigen::Vector3f::Zero());
    const synth::SceneCaster caster(rig.objects);
    for (int i = 0; i < t.height(); ++i)
        for (int j = 0; j < t.width(); ++j) {
            const Eigen::Vector3d ray = t.camera.ray(i, j);
            const auto hit = caster.nearest(Eigen::Vector3d::Zero(), ray);
            if (!hit || hit->object < 0 || hit->t * ray.z() >= max_depth_m) continue;
            const std::size_t k = t.index(i, j);
            const SceneObject& object = rig.objects[static_cast<std::size_t>(hit->object)];
            t.labels[k] = object.label;
            t.object_ids[k] = object.id;
            t.depth[k] = static_cast<float>(hit->t * ray.z());
            const Eigen::Vector3d facing = hit->normal.dot(ray) > 0 ? Eigen::Vector3d(-hit->normal) : hit->normal;
            t.normals[k] = facing.normalized().cast<float>();
            ++t.point_count;
        }
    return t;
}

}  // namespace landsite
