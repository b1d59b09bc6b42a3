#pragma once
// The renderer's GLSL. The files of shaders/ are compiled into the render library (the build runs
// cmake/EmbedShaders.cmake on them whenever one changes), so that an installed landsite needs no
// file beside it; $LANDSITE_SHADER_DIR can replace them at run time while a shader is being worked
// on, so that an edit shows without a rebuild.
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

namespace landsite {

struct BuiltInShader {
    std::string_view name;  // its file's name in shaders/, e.g. "cell.vert"
    std::string_view text;  // that file's bytes as they were at build time
};

// Every file of shaders/, sorted by name.
std::span<const BuiltInShader> builtInShaders();

// The built-in text of shaders/<name>; nullopt when there is no such file.
std::optional<std::string_view> builtInShader(std::string_view name);

// $LANDSITE_SHADER_DIR when it is set and not empty: a folder whose .vert and .frag files the
// renderer reads instead of its built-in ones. Else nullopt.
std::optional<std::filesystem::path> shaderDirOverride();

}  // namespace landsite
