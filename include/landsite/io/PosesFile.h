#pragma once
// The poses of a descent (`landsite analyze --sequence DIR --poses FILE`): one line per frame, in
// frame order, "u v" (or "u,v"): where that frame's ground origin lies in the first frame's ground
// coordinates, metres. '#' starts a comment; blank lines are skipped.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace landsite {

// No descent moves this far: a larger offset is a typo or a unit slip (`1e30` was once taken as it
// stood, and that far out the ground coordinates round away whole cells).
constexpr double kMaxPoseOffset = 1e6;  // metres

// Parses the text of a poses file named `name` (for messages). Throws InputError "NAME:LINE: ..."
// for a line that is not two numbers or whose offset is not finite or over kMaxPoseOffset from the
// first frame's origin, and "NAME: N poses for M data sets" unless there is one pose per frame.
std::vector<Eigen::Vector2d> parsePoses(const std::string& text, const std::string& name, std::size_t frames);

// Reads and parses the poses file at `path`, which must be a regular file (requireRegularFile).
std::vector<Eigen::Vector2d> readPoses(const std::filesystem::path& path, std::size_t frames);

}  // namespace landsite
