#include "landsite/core/Module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace landsite {

void* findModuleEntry(const std::string& name, const std::string& entry, const std::string& build_dir,
                      std::string& why) {
    namespace fs = std::filesystem;
    std::vector<fs::path> places;
    if (const char* dir = std::getenv("LANDSITE_MODULE_DIR"); dir && *dir) places.emplace_back(dir);
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) places.push_back(self.parent_path());
    if (!build_dir.empty()) places.emplace_back(build_dir);
    std::string tried;
    for (const fs::path& dir : places) {
        const fs::path file = dir / name;
        if (!fs::exists(file, ec)) continue;
        void* module = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            tried = file.string() + ": " + ::dlerror();
            continue;
        }
        if (void* address = ::dlsym(module, entry.c_str())) return address;
        tried = file.string() + ": no " + entry;
    }
    why = name + (tried.empty() ? " beside the landsite executable (or in $LANDSITE_MODULE_DIR)" : " (" + tried + ")");
    return nullptr;
}

}  // namespace landsite
