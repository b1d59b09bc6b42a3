// A vertex stream on its own: the attributes it describes, the vertices it uploads and the
// triangles it draws from them.
#include "VertexStream.h"

#include <cstddef>
#include <cstdint>
#include <vector>

#include "PixelTest.h"
#include "ShaderProgram.h"
#include "WindowTexturePass.h"

namespace landsite {
namespace {

using test::near;

struct TaggedVertex {
    float position[3];
    std::uint32_t tag;
};

GLint attribute(GLuint index, GLenum what) {
    GLint value = -1;
    glGetVertexAttribiv(index, what, &value);
    return value;
}

class VertexStreamTest : public test::PassTest {};

TEST_F(VertexStreamTest, AttributesAreFloatsOrIntegersAtTheirOffsetsOneStrideApart) {
    VertexStream stream(sizeof(TaggedVertex));
    stream.floats(0, 3, offsetof(TaggedVertex, position)).unsignedInt(1, offsetof(TaggedVertex, tag));
    glBindVertexArray(stream.array());
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_ENABLED), GL_TRUE);
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_SIZE), 3);
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_INTEGER), GL_FALSE);
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_STRIDE), static_cast<GLint>(sizeof(TaggedVertex)));
    EXPECT_EQ(attribute(0, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING), static_cast<GLint>(stream.buffer()));
    EXPECT_EQ(attribute(1, GL_VERTEX_ATTRIB_ARRAY_SIZE), 1);
    EXPECT_EQ(attribute(1, GL_VERTEX_ATTRIB_ARRAY_TYPE), GL_UNSIGNED_INT);
    EXPECT_EQ(attribute(1, GL_VERTEX_ATTRIB_ARRAY_INTEGER), GL_TRUE);
    EXPECT_EQ(attribute(2, GL_VERTEX_ATTRIB_ARRAY_ENABLED), GL_FALSE);
    glBindVertexArray(0);
}

TEST_F(VertexStreamTest, DrawingUploadsTheVerticesAndDrawsTheirTriangles) {
    // The window texture's shaders, with a white texel: the triangles show white where drawn.
    const ShaderProgram program = loadProgram("ui.vert", "ui.frag", std::nullopt);
    VertexStream stream(sizeof(UiVertex));
    stream.floats(0, 2, offsetof(UiVertex, position)).floats(1, 2, offsetof(UiVertex, uv));
    RgbaImage white(1, 1);
    white.fill(0, 0, 1, 1, Rgba{1.0f, 1.0f, 1.0f, 1.0f});
    GLuint texture = 0;
    uploadWindowTexture(texture, white);
    std::vector<UiVertex> left_half;
    appendWindowRect(left_half, 0, 0, 20, 20, 0.0f, 1.0f);
    clear(40, 20, test::kGrey);
    program.use();
    glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, &windowProjection(40, 20)[0][0]);
    glUniform1i(program.uniform("u_texture"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    stream.drawTriangles(std::span<const UiVertex>(left_half));
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(5, 10), {255, 255, 255}, 0));
    EXPECT_TRUE(near(pic.at(19, 19), {255, 255, 255}, 0));
    EXPECT_TRUE(near(pic.at(25, 10), test::kGrey, 0));
    // The buffer holds the vertices as given.
    std::vector<UiVertex> stored(left_half.size());
    glBindBuffer(GL_ARRAY_BUFFER, stream.buffer());
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(stored.size() * sizeof(UiVertex)), stored.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_FLOAT_EQ(stored[2].position[0], 20.0f);
    EXPECT_FLOAT_EQ(stored[2].position[1], 20.0f);
    EXPECT_FLOAT_EQ(stored[5].uv[1], 1.0f);
    glDeleteTextures(1, &texture);
}

}  // namespace
}  // namespace landsite
