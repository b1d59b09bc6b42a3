#pragma once
// A linked GLSL program built from two shaders of shaders/. Private to the renderer.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <epoxy/gl.h>

namespace landsite {

// A shader's text and what an error message calls it.
struct ShaderSource {
    std::string name;  // "cell.vert (built in)", or the file it was read from
    std::string text;
};

// shaders/<name>: the built-in text, or the file in `dir` when one is given (shaderDirOverride()).
// Throws Error naming the file when `dir` lacks it.
ShaderSource loadShader(std::string_view name, const std::optional<std::filesystem::path>& dir);

class ShaderProgram {
public:
    ShaderProgram() = default;
    // Throws Error naming the shader and quoting the driver's log.
    ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    GLuint id() const { return program_; }
    void use() const { glUseProgram(program_); }
    // -1 for a uniform the program lacks (the GL ignores writes to -1).
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

private:
    GLuint program_ = 0;
};

// The program of shaders/<vertex> and shaders/<fragment>, each as loadShader finds it.
ShaderProgram loadProgram(std::string_view vertex, std::string_view fragment,
                          const std::optional<std::filesystem::path>& dir);

}  // namespace landsite
