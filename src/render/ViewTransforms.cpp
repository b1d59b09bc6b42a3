#include "ViewTransforms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "landsite/render/Camera.h"

namespace landsite {

glm::mat4 windowProjection(int width, int height) {
    return glm::ortho(0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, -1.0f, 1.0f);
}

glm::mat4 cameraMatrix(const CameraPose& pose, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    return projectionMatrix(pose, aspect) * viewMatrix(pose);
}

glm::vec3 toGlm(const Eigen::Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

ImagePlacement placeImage(int image_width, int image_height, int width, int height, const ImageView& view) {
    ImagePlacement placed;
    placed.image_width = image_width;
    placed.image_height = image_height;
    ImageRect& rect = placed.rect;
    if (width > 0 && height > 0) {
        const float iw = static_cast<float>(image_width);
        const float ih = static_cast<float>(image_height);
        const float s = std::min(width / iw, height / ih);
        rect.width = s * iw;
        rect.height = s * ih;
        // Whole-pixel offsets keep texels on pixel centres when the scale is 1.
        rect.x = std::floor((width - rect.width) / 2.0f);
        rect.y = std::floor((height - rect.height) / 2.0f);
        rect = viewedImageRect(rect, view);
    }
    placed.sx = rect.width / image_width;
    placed.sy = rect.height / image_height;
    return placed;
}

DepthRange depthRangeOf(std::span<const Point> points) {
    float nearest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
    for (const Point& p : points)
        if (p.z > 0.0f && std::isfinite(p.z)) {
            nearest = std::min(nearest, p.z);
            farthest = std::max(farthest, p.z);
        }
    if (!(farthest > 0.0f)) return {};
    return {0.5f * nearest, 2.0f * farthest};
}

glm::mat4 pinholeMatrix(const PinholeModel& camera, const ImagePlacement& image, int width, int height,
                        const DepthRange& depth) {
    // Window x of a camera-frame point: rect.x + sx (fx x / z + cx + 0.5), and clip x = ndc x * z
    // with ndc x = 2 window x / width - 1; likewise y, whose ndc runs up while rows run down.
    const float w = static_cast<float>(std::max(width, 1)), h = static_cast<float>(std::max(height, 1));
    const float fx = static_cast<float>(camera.fx), fy = static_cast<float>(camera.fy);
    const float cx = static_cast<float>(camera.cx) + 0.5f, cy = static_cast<float>(camera.cy) + 0.5f;
    const float n = depth.near_m, f = depth.far_m;
    glm::mat4 m(0.0f);  // column-major: m[column][row]
    m[0][0] = 2.0f * image.sx * fx / w;
    m[2][0] = 2.0f * (image.rect.x + image.sx * cx) / w - 1.0f;
    m[1][1] = -2.0f * image.sy * fy / h;
    m[2][1] = 1.0f - 2.0f * (image.rect.y + image.sy * cy) / h;
    m[2][2] = (f + n) / (f - n);
    m[3][2] = -2.0f * f * n / (f - n);
    m[2][3] = 1.0f;  // clip w = z
    return m;
}

}  // namespace landsite
