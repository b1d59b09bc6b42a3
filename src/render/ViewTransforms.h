#pragma once
// The transforms the renderer's passes share: window pixels and the camera to clip space, Eigen to
// GLM, and where the 2D view puts the image in the window. GL-free. Private to the renderer.
#include <Eigen/Core>
#include <glm/glm.hpp>

#include "landsite/render/RankLabel.h"
#include "landsite/render/Renderer.h"
#include "landsite/render/ViewState.h"

namespace landsite {

// Window pixels (origin top left, y down) to clip space.
glm::mat4 windowProjection(int width, int height);
// The camera's projection times its view, for a width x height viewport.
glm::mat4 cameraMatrix(const CameraPose& pose, int width, int height);
glm::vec3 toGlm(const Eigen::Vector3d& v);

// Where the 2D view shows an image_width x image_height image: its rectangle in the window
// (Renderer::imageRect) and the window pixels an image pixel spans each way.
struct ImagePlacement {
    Renderer::ImageRect rect;
    int image_width = 1, image_height = 1;
    float sx = 0, sy = 0;
    // Image point (x, y) (column, row; pixel (i, j) spans [j, j + 1) x [i, i + 1)) in the window.
    WindowPoint toWindow(float x, float y) const { return {rect.x + x * sx, rect.y + y * sy}; }
};
// The image scaled to fit a width x height viewport and centred; an empty rectangle for an empty
// viewport.
ImagePlacement placeImage(int image_width, int image_height, int width, int height);

}  // namespace landsite
