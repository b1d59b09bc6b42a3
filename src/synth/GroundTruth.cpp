#include "landsite/synth/GroundTruth.h"

namespace landsite {

SurfaceLabel GroundTruth::surfaceLabel(int i, int j) const {
    const std::int32_t id = object_ids[index(i, j)];
    return id >= 0 ? objects[static_cast<std::size_t>(id)].label : SurfaceLabel::None;
}

Eigen::Vector3d GroundTruth::point(int i, int j) const {
    return static_cast<double>(depth[index(i, j)]) * camera.ray(i, j);
}

const SceneObject* GroundTruth::findObject(SurfaceLabel label) const {
    for (const SceneObject& o : objects)
        if (o.label == label) return &o;
    return nullptr;
}

}  // namespace landsite
