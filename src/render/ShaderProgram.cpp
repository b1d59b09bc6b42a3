#include "ShaderProgram.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "landsite/core/Error.h"
#include "landsite/render/Shaders.h"

namespace landsite {
namespace {

std::string readShaderFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error("cannot read shader " + file.string() +
                    " (LANDSITE_SHADER_DIR must name a folder holding every .vert and .frag file of "
                    "shaders/; unset it to use the built-in shaders)");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

GLuint compile(GLenum kind, const ShaderSource& source) {
    const GLuint shader = glCreateShader(kind);
    const char* text = source.text.data();
    const auto length = static_cast<GLint>(source.text.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint log_length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
        std::string log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
        glGetShaderInfoLog(shader, log_length, nullptr, log.data());
        glDeleteShader(shader);
        throw Error("shader " + source.name + " does not compile: " + log.c_str());
    }
    return shader;
}

}  // namespace

ShaderSource loadShader(std::string_view name, const std::optional<std::filesystem::path>& dir) {
    if (dir) {
        const std::filesystem::path file = *dir / name;
        return {file.string(), readShaderFile(file)};
    }
    const std::optional<std::string_view> text = builtInShader(name);
    // Only a renderer asking for a name that shaders/ lacks gets here: a bug, not a user's error.
    if (!text) throw Error("no shader " + std::string(name) + " is built in (shaders/ has none of that name)");
    return {std::string(name) + " (built in)", std::string(*text)};
}

ShaderProgram loadProgram(std::string_view vertex, std::string_view fragment,
                          const std::optional<std::filesystem::path>& dir) {
    // The vertex shader is loaded first: the order in which a call's arguments are evaluated is
    // unspecified, and a folder lacking both files should get the same error every time.
    const ShaderSource vertex_source = loadShader(vertex, dir);
    return ShaderProgram(vertex_source, loadShader(fragment, dir));
}

ShaderProgram::ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment);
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
        throw Error("shaders " + vertex.name + " + " + fragment.name + " do not link: " + log.c_str());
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
