#pragma once
// The sim rig's last frame (landsite/capture/SimRigFrameSource.h) as per-pixel ground truth in the
// form synth gives for its own scenes, so that a scene the stereo pipeline made from the rig's
// views is judged like a synthetic one.
#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite {

// Casts every reference pixel's ray against the rig's objects: label, object, true depth and the
// normal facing the camera; nothing (label None) beyond `max_depth_m`, as the stereo pipeline drops
// farther points. spec holds the height, the pallet's tilt and the camera.
GroundTruth groundTruthOfRig(const SimRigTruth& rig, double pallet_tilt_deg, double max_depth_m = 5.0);

}  // namespace landsite
