#pragma once
// A depth camera's frame as a scene: a 16-bit depth PNG (millimetres by default, 0 = no depth: the
// RealSense, ROS and TUM convention) with its colour image, described by a small text file,
// "<name>.depth" (docs/dataset-format.md):
//
//   # landsite depth 1
//   depth = frame-depth.png      16-bit PNG, one channel; paths are relative to this file
//   color = frame-color.png      optional, the same size (8 or 16 bit, grey or colour)
//   fx = 525                     pinhole intrinsics of the depth image, pixels
//   fy = 525
//   cx = 319.5
//   cy = 239.5
//   depth_scale = 1000           optional: depth units per metre (TUM's files: 5000)
//   baseline = 0.05              optional, metres: the disparities a stereo camera would have
//   time = 1239650120            optional, seconds; default: the depth file's time
#include <cstdint>
#include <filesystem>
#include <string>

#include "landsite/core/Scene.h"
#include "landsite/io/ImageCodec.h"

namespace landsite {

inline constexpr const char* kDepthSceneMagic = "# landsite depth 1";

struct DepthSceneFile {
    std::filesystem::path depth, color;  // color empty: none
    double fx = 0, fy = 0, cx = 0, cy = 0;
    double depth_scale = 1000;
    double baseline = 0;   // 0: disparities unknown
    std::int64_t time = 0;  // 0: not given
};

// Throws InputError "NAME: line N: ..." for a missing or unknown key, a value that is not a
// positive finite number where one is needed, or a second magic line's absence.
DepthSceneFile parseDepthSceneFile(const std::string& text, const std::string& name, const std::filesystem::path& folder);

// Each pixel with depth > 0 becomes the point (j - cx) z / fx, (i - cy) z / fy, z, with the colour
// image's colour (white without one) and, with a baseline, the disparity fx B / z in the thesis's
// units (1/256 pixel). Throws InputError naming `name` for a depth image that is not 16-bit single
// channel, or a colour image of another size.
Scene sceneFromDepth(const DecodedImage& depth, const DecodedImage* color, const DepthSceneFile& spec,
                     const std::string& name);

// The file, its two images read and combined.
Scene readDepthScene(const std::filesystem::path& path, const std::string& text);

}  // namespace landsite
