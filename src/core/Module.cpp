#include "landsite/core/Module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace landsite {
namespace {

namespace fs = std::filesystem;

// Whether `path` is `folder` or lies under it.
bool isWithin(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

// Where a module may be, in the order tried.
std::vector<fs::path> moduleFolders() {
    std::vector<fs::path> places;
    if (const char* dir = std::getenv("LANDSITE_MODULE_DIR"); dir && *dir) places.emplace_back(dir);
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return places;
    const fs::path bin = self.parent_path();
    places.push_back(bin);
#ifdef LANDSITE_MODULE_INSTALL_DIR
    places.push_back((bin / LANDSITE_MODULE_INSTALL_DIR).lexically_normal());
#endif
#ifdef LANDSITE_MODULE_BUILD_DIR
    const fs::path build = fs::weakly_canonical(LANDSITE_MODULE_BUILD_DIR, ec);
    if (!ec && isWithin(self, build)) places.push_back(build);
#endif
    return places;
}

std::string listed(const std::vector<fs::path>& places) {
    std::string out;
    for (const fs::path& dir : places) out += (out.empty() ? "" : ", ") + dir.string();
    return out.empty() ? "any folder" : out;
}

}  // namespace

void* findModuleEntry(const std::string& name, const std::string& entry, std::string& why) {
    const std::vector<fs::path> places = moduleFolders();
    std::error_code ec;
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
    if (tried.empty()) tried = "not in " + listed(places) + "; $LANDSITE_MODULE_DIR may name its folder";
    why = name + " (" + tried + ")";
    return nullptr;
}

}  // namespace landsite
