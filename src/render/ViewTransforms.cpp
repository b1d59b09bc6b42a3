#include "ViewTransforms.h"

#include <algorithm>
#include <cmath>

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

ImagePlacement placeImage(int image_width, int image_height, int width, int height) {
    ImagePlacement placed;
    placed.image_width = image_width;
    placed.image_height = image_height;
    Renderer::ImageRect& rect = placed.rect;
    if (width > 0 && height > 0) {
        const float iw = static_cast<float>(image_width);
        const float ih = static_cast<float>(image_height);
        const float s = std::min(width / iw, height / ih);
        rect.width = s * iw;
        rect.height = s * ih;
        // Whole-pixel offsets keep texels on pixel centres when the scale is 1.
        rect.x = std::floor((width - rect.width) / 2.0f);
        rect.y = std::floor((height - rect.height) / 2.0f);
    }
    placed.sx = rect.width / image_width;
    placed.sy = rect.height / image_height;
    return placed;
}

}  // namespace landsite
