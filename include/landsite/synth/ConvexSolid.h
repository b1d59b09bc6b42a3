#pragma once
// The primitives of the ray caster. Every object of a synthetic scene is convex (the ground is a
// half space, boxes and wedges are cut by planes, a half barrel is a cylinder cut by planes), so a
// ray enters it where the last of its boundaries is crossed inward and leaves where the first is
// crossed outward: one intersection routine for every shape. Public, so that other renderers (the
// capture layer's sim rig) cast rays at synth's scenes from their own eyes.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/StereoCamera.h"

namespace landsite::synth {

struct HalfSpace {  // normal . X <= offset inside; normal points out of the solid
    Eigen::Vector3d normal;
    double offset;
    static HalfSpace through(const Eigen::Vector3d& outward, const Eigen::Vector3d& point) {
        return {outward, outward.dot(point)};
    }
};

struct InfiniteCylinder {  // |X - origin| measured across `axis` <= radius inside
    Eigen::Vector3d origin;
    Eigen::Vector3d axis;  // unit
    double radius;
};

struct RayHit {
    // The hit is eye + t * direction: from the camera centre along a direction with z = 1, t is
    // the hit's depth.
    double t;
    Eigen::Vector3d normal;  // unit, out of the solid at the entry
};

struct PixelRect {
    int i0, i1, j0, j1;  // rows [i0, i1], columns [j0, j1]
    bool contains(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
};

class ConvexSolid {
public:
    ConvexSolid(int object_id, std::vector<HalfSpace> planes,
                std::optional<InfiniteCylinder> cylinder = std::nullopt,
                std::vector<Eigen::Vector3d> hull = {});

    int objectId() const { return object_id_; }
    // Turns the solid by `r` about the camera centre.
    void rotate(const Eigen::Matrix3d& r);
    // The entry of the ray from the camera centre along `direction` (z = 1), if it hits.
    std::optional<RayHit> intersect(const Eigen::Vector3d& direction) const;
    // The entry of the ray from `eye` along `direction`, if it hits in front of the eye.
    std::optional<RayHit> intersect(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) const;
    // Pixels that can see the solid: the projection of its hull points, or the whole image when
    // it has none (the ground) or reaches behind the camera.
    PixelRect pixelRect(const StereoCamera& camera) const;

private:
    int object_id_;
    std::vector<HalfSpace> planes_;
    std::optional<InfiniteCylinder> cylinder_;
    std::vector<Eigen::Vector3d> hull_;  // points whose convex hull holds the solid
};

// The solid that `object` describes (its shape, frame and size, as the ground truth gives them),
// so that the layouts and scenes read back or put together from objects get the same solids.
// Throws InputError for a shape that is not "plane", "box", "wedge" or "half_cylinder".
ConvexSolid solidOf(const SceneObject& object);

}  // namespace landsite::synth
