#include "SceneBuffers.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::uint8_t toByte(float v, float maxval) {
    const float t = std::clamp(v / maxval, 0.0f, 1.0f);
    return static_cast<std::uint8_t>(t * 255.0f + 0.5f);
}

}  // namespace

CellOrderedPoints orderPointsByCell(const Scene& scene, int rows, int cols) {
    const int w = scene.width(), h = scene.height();
    const std::size_t cells = rows > 0 && cols > 0 ? static_cast<std::size_t>(rows) * cols : 0;
    const float maxval = scene.image.maxval > 0 ? static_cast<float>(scene.image.maxval) : 255.0f;
    // Counting sort: one pass to count, one to place.
    std::vector<std::uint32_t> cell_of(scene.points.size());
    std::vector<std::uint32_t> bucket(cells + 2, 0);  // +1: the "no cell" bucket
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const Point& p = scene.points[k];
        std::uint32_t id = 0;
        if (cells && w > 0 && h > 0 && p.i >= 0 && p.i < h && p.j >= 0 && p.j < w &&
            std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
            const auto r = static_cast<std::uint32_t>(static_cast<std::int64_t>(p.i) * rows / h);
            const auto c = static_cast<std::uint32_t>(static_cast<std::int64_t>(p.j) * cols / w);
            id = r * static_cast<std::uint32_t>(cols) + c + 1;
        }
        cell_of[k] = id;
        ++bucket[id == 0 ? cells + 1 : id];
    }
    CellOrderedPoints out;
    out.first.assign(cells, 0);
    out.count.assign(cells, 0);
    std::vector<std::uint32_t> next(cells + 2, 0);
    std::uint32_t offset = 0;
    for (std::size_t b = 1; b < cells + 2; ++b) {
        next[b] = offset;
        if (b <= cells) {
            out.first[b - 1] = offset;
            out.count[b - 1] = bucket[b];
        }
        offset += bucket[b];
    }
    out.vertices.resize(scene.points.size());
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const Point& p = scene.points[k];
        const std::uint32_t id = cell_of[k];
        PointVertex& v = out.vertices[next[id == 0 ? cells + 1 : id]++];
        v = {p.x, p.y, p.z, toByte(p.r, maxval), toByte(p.g, maxval), toByte(p.b, maxval), 255, id};
    }
    return out;
}

SceneBuffers::SceneBuffers(const Scene& scene, int rows, int cols) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    const bool has_image = !scene.image.empty() && scene.image.rgb.size() ==
                                                       static_cast<std::size_t>(scene.width()) *
                                                           scene.height() * 3;
    if (has_image && (scene.width() > max_size || scene.height() > max_size))
        throw InputError("the image is " + std::to_string(scene.width()) + " x " +
                         std::to_string(scene.height()) + " pixels; this GL draws at most " +
                         std::to_string(max_size) + " a side");
    image_width_ = has_image ? scene.width() : std::max(scene.width(), 1);
    image_height_ = has_image ? scene.height() : std::max(scene.height(), 1);

    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (has_image) {
        const std::vector<std::uint8_t> rgb = scene.image.toRgb8();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, scene.width(), scene.height(), 0, GL_RGB,
                     GL_UNSIGNED_BYTE, rgb.data());
    } else {
        const std::uint8_t grey[3] = {64, 64, 64};  // no image: a neutral ground under the grid
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, grey);
    }
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);

    CellOrderedPoints points = orderPointsByCell(scene, rows, cols);
    first_ = std::move(points.first);
    count_ = std::move(points.count);
    point_count_ = static_cast<GLsizei>(points.vertices.size());
    glGenVertexArrays(1, &point_vao_);
    glGenBuffers(1, &point_vbo_);
    glBindVertexArray(point_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, point_vbo_);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(points.vertices.size() * sizeof(PointVertex)),
                 points.vertices.data(), GL_STATIC_DRAW);
    setPointStride(1);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneBuffers::setPointStride(int step) const {
    glBindBuffer(GL_ARRAY_BUFFER, point_vbo_);
    const auto stride = static_cast<GLsizei>(sizeof(PointVertex) * static_cast<std::size_t>(step));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(PointVertex, x)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<void*>(offsetof(PointVertex, r)));
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride,
                           reinterpret_cast<void*>(offsetof(PointVertex, id)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

SceneBuffers::~SceneBuffers() {
    glDeleteBuffers(1, &point_vbo_);
    glDeleteVertexArrays(1, &point_vao_);
    glDeleteTextures(1, &texture_);
}

}  // namespace landsite
