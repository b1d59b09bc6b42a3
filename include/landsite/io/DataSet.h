#pragma once
// The thesis's data set: a binary PPM (P6) whose comment lines carry the point cloud.
//
//   P6
//   #time=<seconds since the epoch>
//   #pointcount=<N>
//   #<x> <y> <z> <r> <g> <b> <i> <j> <d>        (N lines)
//   <width> <height>
//   <maxval>
//   <width * height * 3 samples, 1 byte each, or 2 bytes big-endian when maxval > 255>
//
// The reader also takes the spelling of Cloud::Open's comment ("# time = ", "# point count = ",
// "# x y z ..."), CRLF line ends and maxval up to 65535. docs/dataset-format.md has the details.
#include <cstddef>
#include <filesystem>
#include <string>

#include "landsite/core/Scene.h"

namespace landsite {

// Reads a data set. Throws InputError naming the file, and the line where it helps, for anything
// that is not a well-formed data set (see docs/dataset-format.md for the list).
Scene readDataSet(const std::filesystem::path& path);

// Parses a data set held in memory; `name` is used in error messages.
Scene parseDataSet(const char* data, std::size_t size, const std::string& name);

namespace detail {
// readDataSet through a buffer of `chunk_bytes` (1 MiB in readDataSet): tests read with small ones
// to meet every way a line or the pixel data can straddle two reads.
Scene readDataSet(const std::filesystem::path& path, std::size_t chunk_bytes);
}  // namespace detail

// The bytes Cloud::Save writes for a scene.
std::string formatDataSet(const Scene& scene);

struct WriteOptions {
    bool overwrite = false;  // replace an existing file instead of failing
};

// Writes the data set through a temporary file in the same folder and a rename, so that a reader
// never sees half a file. Fails (InputError) if `path` exists and overwrite is off.
void writeDataSet(const Scene& scene, const std::filesystem::path& path,
                  const WriteOptions& options = {});

// Writes the data set into `folder` under the thesis's name for a saved scene, "<timestamp>.ppm",
// or "<timestamp>-2.ppm", "-3", ... for the first that is free, and returns the path. The name is
// taken as the file is placed (io/OutputSet.h), so parallel writers never take the same one.
std::filesystem::path writeDataSetNumbered(const Scene& scene, const std::filesystem::path& folder);

}  // namespace landsite
