#pragma once
// The scene's GPU side: the reference image as a texture and the points as one vertex buffer
// sorted by grid cell, so that the overlay of a selected cell is one glDrawArrays of its range.
// Private to the renderer.
#include <cstdint>
#include <vector>

#include <epoxy/gl.h>

#include "landsite/core/Scene.h"

namespace landsite {

struct PointVertex {
    float x, y, z;
    std::uint8_t r, g, b, a;
    std::uint32_t id;  // cell index + 1; 0 for a point outside the image
};

// The points grouped by cell with the binning's rule (c = j*C/W, r = i*R/H), cells row-major,
// points outside the image (or not finite) last; first/count give each cell's range.
struct CellOrderedPoints {
    std::vector<PointVertex> vertices;
    std::vector<std::uint32_t> first, count;  // rows * cols
};
CellOrderedPoints orderPointsByCell(const Scene& scene, int rows, int cols);

class SceneBuffers {
public:
    SceneBuffers(const Scene& scene, int rows, int cols);  // throws Error if the image is too big
    ~SceneBuffers();
    SceneBuffers(const SceneBuffers&) = delete;
    SceneBuffers& operator=(const SceneBuffers&) = delete;

    GLuint texture() const { return texture_; }
    GLuint pointArray() const { return point_vao_; }
    GLsizei pointCount() const { return point_count_; }
    // The range of cell k's points in the vertex buffer.
    GLint cellFirst(int k) const { return static_cast<GLint>(first_[k]); }
    GLsizei cellCount(int k) const { return static_cast<GLsizei>(count_[k]); }
    int cellTotal() const { return static_cast<int>(first_.size()); }
    // Points the attributes of the point array at every step-th vertex (1: all), so that a draw
    // of n / step vertices is an even subsample. The point array must be bound.
    void setPointStride(int step) const;
    int imageWidth() const { return image_width_; }
    int imageHeight() const { return image_height_; }

private:
    GLuint texture_ = 0, point_vao_ = 0, point_vbo_ = 0;
    GLsizei point_count_ = 0;
    std::vector<std::uint32_t> first_, count_;
    int image_width_ = 0, image_height_ = 0;
};

}  // namespace landsite
