#pragma once
// The nearest surface of a scene along a ray from any eye: synth's renderer casts from the
// reference camera's centre, the capture layer's sim rig from each camera of its stereo pair and
// the evaluation's rig truth from the reference camera.
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "landsite/synth/ConvexSolid.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite::synth {

struct SceneHit {
    double t = 0;    // along the direction given: from the camera centre along z = 1, the depth
    int object = -1;  // the object's index, objects[object]
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // out of the solid, as the solid gives it
};

class SceneCaster {
public:
    // The solids of `objects`, made by solidOf (InputError for an unknown shape).
    explicit SceneCaster(const std::vector<SceneObject>& objects);
    // `solids` as given (a layout's, turned with its objects), solids[k] the solid of objects[k].
    SceneCaster(std::vector<ConvexSolid> solids, const std::vector<SceneObject>& objects);

    // The nearest surface along eye + t * direction, t > 0. A solid is tried only where the ray
    // meets its bounding sphere before the nearest hit so far.
    std::optional<SceneHit> nearest(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) const {
        const double length = direction.norm();
        return nearest(eye, direction, [&](std::size_t k, const std::optional<SceneHit>& best) {
            return !missesBound(k, eye, direction, length, best);
        });
    }
    // The same, trying solid k only when may_hit(k, best hit so far) holds: a caller that knows
    // more (synth's renderer knows which solids a pixel can see from the camera centre) culls with
    // that instead of the spheres.
    template <class MayHit>
    std::optional<SceneHit> nearest(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, MayHit&& may_hit) const {
        std::optional<SceneHit> best;
        for (std::size_t k = 0; k < solids_.size(); ++k) {
            if (!may_hit(k, best)) continue;
            const auto entry = solids_[k].intersect(eye, direction);
            if (!entry || (best && entry->t >= best->t)) continue;
            best = SceneHit{entry->t, static_cast<int>(k), entry->normal};
        }
        return best;
    }

private:
    static constexpr double kUnbounded = std::numeric_limits<double>::infinity();
    // Whether the ray passes wide of solid k's bounding sphere, or reaches it only beyond `best`
    // (never for an unbounded solid).
    bool missesBound(std::size_t k, const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, double length,
                     const std::optional<SceneHit>& best) const;

    struct Bound {
        Eigen::Vector3d centre;
        double radius;  // infinite for what has no size (the ground)
    };
    std::vector<ConvexSolid> solids_;
    std::vector<Bound> bounds_;
};

}  // namespace landsite::synth
