#include "landsite/synth/SceneCaster.h"

#include <stdexcept>
#include <string>

namespace landsite::synth {
namespace {

std::vector<ConvexSolid> solidsOf(const std::vector<SceneObject>& objects) {
    std::vector<ConvexSolid> solids;
    solids.reserve(objects.size());
    for (const SceneObject& o : objects) solids.push_back(solidOf(o));
    return solids;
}

}  // namespace

SceneCaster::SceneCaster(const std::vector<SceneObject>& objects) : SceneCaster(solidsOf(objects), objects) {}

SceneCaster::SceneCaster(std::vector<ConvexSolid> solids, const std::vector<SceneObject>& objects)
    : solids_(std::move(solids)) {
    if (solids_.size() != objects.size())
        throw std::logic_error("SceneCaster: " + std::to_string(solids_.size()) + " solids for " +
                            std::to_string(objects.size()) + " objects");
    for (const SceneObject& o : objects) {
        Bound b{o.centre, kUnbounded};
        if (o.shape != "plane") {
            // Boxes stand about their centre; wedges and half barrels on their footprint's centre,
            // rising size.z along their up axis.
            if (o.shape != "box") b.centre += o.axes.col(2) * (0.5 * o.size.z());
            b.radius = 0.5 * o.size.norm() + 1e-6;
        }
        bounds_.push_back(b);
    }
}

bool SceneCaster::missesBound(std::size_t k, const Eigen::Vector3d& eye, const Eigen::Vector3d& direction,
                              double length, const std::optional<SceneHit>& best) const {
    const Bound& b = bounds_[k];
    if (b.radius == kUnbounded) return false;
    const Eigen::Vector3d to_centre = b.centre - eye;
    const double along = to_centre.dot(direction) / (length * length);  // in units of t
    if ((to_centre - along * direction).squaredNorm() > b.radius * b.radius) return true;
    return best && (along - best->t) * length > b.radius;
}

}  // namespace landsite::synth
