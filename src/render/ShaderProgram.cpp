#include "ShaderProgram.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::string readSource(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error("cannot read shader " + file.string() +
                    " (set LANDSITE_SHADER_DIR to the folder holding the .vert and .frag files)");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

GLuint compile(GLenum kind, const std::filesystem::path& file) {
    const std::string source = readSource(file);
    const GLuint shader = glCreateShader(kind);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw Error("shader " + file.string() + " does not compile: " + log.c_str());
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& vertex_file,
                             const std::filesystem::path& fragment_file) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_file);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment_file);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program_, length, nullptr, log.data());
        glDeleteProgram(program_);
        program_ = 0;
        throw Error("shaders " + vertex_file.string() + " + " + fragment_file.string() +
                    " do not link: " + log.c_str());
    }
}

ShaderProgram::~ShaderProgram() {
    if (program_) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : program_(std::exchange(other.program_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (program_) glDeleteProgram(program_);
        program_ = std::exchange(other.program_, 0);
    }
    return *this;
}

}  // namespace landsite
