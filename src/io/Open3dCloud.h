#pragma once
// What the io layer needs of Open3D: a cloud file decoded. The implementation is the module
// liblandsite_open3d.so (Open3dCloudModule.cpp), loaded with the first PCD or PLY file: Open3D
// brings about 100 shared libraries whose loading would cost every landsite command 60 ms at start.
#include <string>

#include "landsite/io/PointCloudFile.h"

namespace landsite {

extern "C" {
// false with `error` set (one line, Open3D's or RPly's reason) when the file cannot be decoded.
using DecodeCloudFn = bool (*)(const char* path, const char* format, DecodedCloud* out, std::string* error);
}
inline constexpr const char* kOpen3dModuleName = "liblandsite_open3d.so";
inline constexpr const char* kDecodeCloudEntry = "landsite_decode_cloud";

}  // namespace landsite
