#include "landsite/render/Shaders.h"

#include <algorithm>
#include <cstdlib>

namespace landsite {

std::optional<std::string_view> builtInShader(std::string_view name) {
    const std::span<const BuiltInShader> all = builtInShaders();
    const auto it = std::lower_bound(all.begin(), all.end(), name,
                                     [](const BuiltInShader& s, std::string_view n) { return s.name < n; });
    if (it == all.end() || it->name != name) return std::nullopt;
    return it->text;
}

std::optional<std::filesystem::path> shaderDirOverride() {
    const char* dir = std::getenv("LANDSITE_SHADER_DIR");
    if (!dir || !*dir) return std::nullopt;
    return std::filesystem::path(dir);
}

}  // namespace landsite
