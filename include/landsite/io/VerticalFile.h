#pragma once
// A data set's vertical from an IMU or a pose, in a sidecar beside it: `scene.ppm` has
// `scene.up`, a text file whose one line holds the vertical in the camera frame (x right, y down
// the image, z along the optical axis), of either sense (the analysis turns it toward the camera,
// as it does --up) and any length. `#` starts a
// comment; commas or spaces separate the numbers. docs/dataset-format.md describes it.
#include <filesystem>

#include <Eigen/Core>

namespace landsite {

// scene.ppm -> scene.up (the data set's path with its extension replaced).
std::filesystem::path verticalFileFor(const std::filesystem::path& data_set);

// The unit vertical the file gives. Throws InputError (FILE:LINE: ...) for a missing file, a line
// that is not three numbers, a number that is not finite, a vector of zero length, or no line.
Eigen::Vector3d readVerticalFile(const std::filesystem::path& path);

}  // namespace landsite
