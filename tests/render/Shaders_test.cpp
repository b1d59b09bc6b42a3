// The shaders compiled into the renderer against the files of shaders/: the build regenerates the
// table when a file changes, and these tests fail if it ever did not. Every file of shaders/ is
// one the renderer links (the headless tests build a renderer from the built-in text alone).
#include "landsite/render/Shaders.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace landsite {
namespace {

const std::filesystem::path kShaderDir = LANDSITE_SOURCE_DIR "/shaders";

bool isShaderFile(const std::filesystem::path& file) {
    return file.extension() == ".vert" || file.extension() == ".frag";
}

std::string readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TEST(Shaders, EveryFileOfShadersIsBuiltInByteForByte) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kShaderDir)) {
        if (!isShaderFile(entry.path())) continue;
        ++files;
        const std::string name = entry.path().filename().string();
        const std::optional<std::string_view> text = builtInShader(name);
        ASSERT_TRUE(text.has_value()) << name << " is not built in";
        EXPECT_TRUE(*text == readBytes(entry.path())) << name << " differs from its built-in text";
    }
    EXPECT_GT(files, 0) << "no shader files in " << kShaderDir;
}

TEST(Shaders, EveryBuiltInShaderIsAFileOfShaders) {
    std::set<std::string> names;
    for (const BuiltInShader& shader : builtInShaders()) {
        EXPECT_TRUE(std::filesystem::is_regular_file(kShaderDir / shader.name)) << shader.name;
        EXPECT_TRUE(names.insert(std::string(shader.name)).second) << shader.name << " twice";
    }
}

TEST(Shaders, LookupFindsEachBuiltInShaderAndNothingElse) {
    for (const BuiltInShader& shader : builtInShaders()) {
        const std::optional<std::string_view> text = builtInShader(shader.name);
        ASSERT_TRUE(text.has_value()) << shader.name;
        EXPECT_EQ(text->data(), shader.text.data()) << shader.name;
    }
    EXPECT_FALSE(builtInShader("missing.frag").has_value());
    EXPECT_FALSE(builtInShader("").has_value());
    EXPECT_FALSE(builtInShader("cell").has_value());
}

TEST(Shaders, TheOverrideFolderComesFromTheEnvironment) {
    ::unsetenv("LANDSITE_SHADER_DIR");
    EXPECT_FALSE(shaderDirOverride().has_value());
    ::setenv("LANDSITE_SHADER_DIR", "", 1);
    EXPECT_FALSE(shaderDirOverride().has_value());
    ::setenv("LANDSITE_SHADER_DIR", "/some/shaders", 1);
    EXPECT_EQ(shaderDirOverride(), std::filesystem::path("/some/shaders"));
    ::unsetenv("LANDSITE_SHADER_DIR");
}

}  // namespace
}  // namespace landsite
