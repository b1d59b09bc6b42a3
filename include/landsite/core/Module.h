#pragma once
// Parts of landsite whose libraries are heavy to load (OpenCV's videoio: about 240 shared
// libraries; Open3D: about 100) live in modules opened only when they are needed, so that every
// other command starts without them.
#include <string>

namespace landsite {

// The address of `entry` in the module file `name` ("liblandsite_open3d.so"), looked for in
// $LANDSITE_MODULE_DIR, beside the running executable, and in `build_dir` (the build tree the
// binary came from; empty: not looked in). The module stays loaded for the process. nullptr with
// `why` set ("... beside the landsite executable (or in $LANDSITE_MODULE_DIR)") when it is missing.
void* findModuleEntry(const std::string& name, const std::string& entry, const std::string& build_dir,
                      std::string& why);

}  // namespace landsite
