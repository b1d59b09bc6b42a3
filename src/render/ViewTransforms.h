#pragma once
// The transforms the renderer's passes share: window pixels and the camera to clip space, Eigen to
// GLM, and where the 2D view puts the image in the window. GL-free. Private to the renderer.
#include <span>

#include <Eigen/Core>
#include <glm/glm.hpp>

#include "landsite/analysis/PinholeModel.h"
#include "landsite/core/Point.h"
#include "landsite/render/ImageView.h"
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
    ImageRect rect;
    int image_width = 1, image_height = 1;
    float sx = 0, sy = 0;
    // Image point (x, y) (column, row; pixel (i, j) spans [j, j + 1) x [i, i + 1)) in the window.
    WindowPoint toWindow(float x, float y) const { return {rect.x + x * sx, rect.y + y * sy}; }
};
// The image scaled to fit a width x height viewport and centred, then zoomed and panned by `view`;
// an empty rectangle for an empty viewport.
ImagePlacement placeImage(int image_width, int image_height, int width, int height, const ImageView& view = {});

// How far along the optical axis the 2D overlay's depth buffer reaches, metres.
struct DepthRange {
    float near_m = 0.01f, far_m = 1000.0f;
};
// Around the points in front of the camera (z > 0) with room for planes beyond the points: half the
// nearest z to twice the farthest; the default range when there are none.
DepthRange depthRangeOf(std::span<const Point> points);

// The reference camera's own projection into the 2D view: camera-frame points to clip space so that
// a point lands where `image` shows the pixel PinholeModel::project gives it (pixel (i, j)'s centre
// at image point (j + 0.5, i + 0.5)), in a width x height viewport; z from depth.near_m to
// depth.far_m maps to depths -1 to 1. This is what puts a selected cell's points and plane over
// that cell's pixels however the 3D camera is turned.
glm::mat4 pinholeMatrix(const PinholeModel& camera, const ImagePlacement& image, int width, int height,
                        const DepthRange& depth);

}  // namespace landsite
