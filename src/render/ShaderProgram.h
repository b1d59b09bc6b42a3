#pragma once
// A linked GLSL program built from two files of the shader folder. Private to the renderer.
#include <filesystem>
#include <string>

#include <epoxy/gl.h>

namespace landsite {

class ShaderProgram {
public:
    ShaderProgram() = default;
    // Throws Error naming the file and quoting the driver's log.
    ShaderProgram(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file);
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

}  // namespace landsite
