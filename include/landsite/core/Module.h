#pragma once
// Parts of landsite whose libraries are heavy to load (OpenCV's videoio: about 240 shared
// libraries; Open3D: about 100) live in modules opened only when they are needed, so that every
// other command starts without them.
#include <string>

namespace landsite {

// The address of `entry` in the module file `name` ("liblandsite_open3d.so"), looked for in
// $LANDSITE_MODULE_DIR, beside the running executable, in the installed module folder (LIBDIR/
// landsite, found relative to the executable) and, for a program of the build tree only (a test),
// in the build folder: an installed copy never loads a stale module from where it was built. The
// module stays loaded for the process. nullptr with `why` set (what was tried, where) when it
// cannot be loaded.
void* findModuleEntry(const std::string& name, const std::string& entry, std::string& why);

}  // namespace landsite
