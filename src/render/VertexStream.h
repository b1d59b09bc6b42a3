#pragma once
// A vertex array with one buffer of vertices rewritten every frame (GL_STREAM_DRAW): what each
// pass that builds its vertices on the CPU draws from. Private to the renderer; needs the GL
// context it was made in.
#include <cstddef>
#include <span>

#include <epoxy/gl.h>

namespace landsite {

class VertexStream {
public:
    // An array of vertices `stride` bytes apart; describe them with floats() and
    // unsignedInt() next.
    explicit VertexStream(std::size_t stride);
    ~VertexStream();
    VertexStream(const VertexStream&) = delete;
    VertexStream& operator=(const VertexStream&) = delete;

    // Attribute `index`: `size` floats at `offset` bytes into each vertex.
    VertexStream& floats(GLuint index, GLint size, std::size_t offset);
    // Attribute `index`: one unsigned integer at `offset`, read as an integer (a cell id).
    VertexStream& unsignedInt(GLuint index, std::size_t offset);

    // Replaces the buffer's vertices with `vertices` and draws them as triangles.
    template <typename Vertex>
    void drawTriangles(std::span<const Vertex> vertices) const {
        upload(vertices.data(), vertices.size_bytes());
        draw(GL_TRIANGLES, static_cast<GLsizei>(vertices.size()));
    }

    GLuint array() const { return vao_; }
    GLuint buffer() const { return vbo_; }

private:
    VertexStream& attribute(GLuint index, GLint size, GLenum type, std::size_t offset);
    void upload(const void* data, std::size_t bytes) const;
    void draw(GLenum mode, GLsizei count) const;

    GLuint vao_ = 0, vbo_ = 0;
    GLsizei stride_ = 0;
};

}  // namespace landsite
