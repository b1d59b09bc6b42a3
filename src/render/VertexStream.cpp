#include "VertexStream.h"

namespace landsite {

VertexStream::VertexStream(std::size_t stride) : stride_(static_cast<GLsizei>(stride)) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
}

VertexStream::~VertexStream() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

VertexStream& VertexStream::floats(GLuint index, GLint size, std::size_t offset) {
    return attribute(index, size, GL_FLOAT, offset);
}

VertexStream& VertexStream::unsignedInt(GLuint index, std::size_t offset) {
    return attribute(index, 1, GL_UNSIGNED_INT, offset);
}

VertexStream& VertexStream::attribute(GLuint index, GLint size, GLenum type, std::size_t offset) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(index);
    const void* at = reinterpret_cast<const void*>(offset);
    if (type == GL_FLOAT)
        glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride_, at);
    else
        glVertexAttribIPointer(index, size, type, stride_, at);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return *this;
}

void VertexStream::upload(const void* data, std::size_t bytes) const {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void VertexStream::draw(GLenum mode, GLsizei count) const {
    glBindVertexArray(vao_);
    glDrawArrays(mode, 0, count);
    glBindVertexArray(0);
}

}  // namespace landsite
