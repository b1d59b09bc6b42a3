#pragma once
// Where things are in each preset: the objects of the ground truth and the solids the rays hit.
// Public, so that a scene's objects can be had without rendering it.
#include <vector>

#include "landsite/synth/ConvexSolid.h"
#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/SynthSpec.h"

namespace landsite::synth {

struct SceneLayout {
    std::vector<SceneObject> objects;  // objects[0] is the ground
    std::vector<ConvexSolid> solids;   // one per object, solids[k].objectId() == k
    std::vector<ClearArea> clear_areas;
    std::vector<HoleRegion> holes;
    Eigen::Vector3d up{0.0, 0.0, -1.0};
    Eigen::Vector3d ground_normal{0.0, 0.0, -1.0};
};

// The preset of spec.scene at spec's height, tilt and seed (debris positions come from the seed).
SceneLayout buildLayout(const SynthSpec& spec);

}  // namespace landsite::synth
