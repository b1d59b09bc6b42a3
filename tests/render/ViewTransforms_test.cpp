#include "ViewTransforms.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "landsite/analysis/PinholeModel.h"
#include "landsite/render/Camera.h"

namespace landsite {
namespace {

TEST(ViewTransforms, AnImageAtItsOwnSizeFillsTheWindowPixelForPixel) {
    const ImagePlacement placed = placeImage(160, 120, 160, 120);
    EXPECT_FLOAT_EQ(placed.rect.x, 0.0f);
    EXPECT_FLOAT_EQ(placed.rect.y, 0.0f);
    EXPECT_FLOAT_EQ(placed.rect.width, 160.0f);
    EXPECT_FLOAT_EQ(placed.rect.height, 120.0f);
    EXPECT_FLOAT_EQ(placed.sx, 1.0f);
    EXPECT_FLOAT_EQ(placed.sy, 1.0f);
}

TEST(ViewTransforms, AWideWindowCentresTheImageAtAWholePixel) {
    const ImagePlacement placed = placeImage(160, 120, 261, 120);
    EXPECT_FLOAT_EQ(placed.rect.x, 50.0f);  // floor(101 / 2)
    EXPECT_FLOAT_EQ(placed.rect.y, 0.0f);
    EXPECT_FLOAT_EQ(placed.rect.width, 160.0f);
    const WindowPoint p = placed.toWindow(10.0f, 20.0f);
    EXPECT_FLOAT_EQ(p.x, 60.0f);
    EXPECT_FLOAT_EQ(p.y, 20.0f);
}

TEST(ViewTransforms, ATallWindowScalesTheImageToItsWidth) {
    const ImagePlacement placed = placeImage(4, 2, 8, 8);
    EXPECT_FLOAT_EQ(placed.sx, 2.0f);
    EXPECT_FLOAT_EQ(placed.sy, 2.0f);
    EXPECT_FLOAT_EQ(placed.rect.y, 2.0f);
    const WindowPoint p = placed.toWindow(1.5f, 0.5f);
    EXPECT_FLOAT_EQ(p.x, 3.0f);
    EXPECT_FLOAT_EQ(p.y, 3.0f);
}

TEST(ViewTransforms, AnEmptyWindowHasAnEmptyImageRect) {
    const ImagePlacement placed = placeImage(160, 120, 0, 120);
    EXPECT_FLOAT_EQ(placed.rect.width, 0.0f);
    EXPECT_FLOAT_EQ(placed.rect.height, 0.0f);
    EXPECT_FLOAT_EQ(placed.sx, 0.0f);
}

TEST(ViewTransforms, WindowProjectionMapsTheWindowCornersToClipCorners) {
    const glm::mat4 m = windowProjection(200, 100);
    const glm::vec4 top_left = m * glm::vec4(0, 0, 0, 1), bottom_right = m * glm::vec4(200, 100, 0, 1);
    EXPECT_FLOAT_EQ(top_left.x, -1.0f);
    EXPECT_FLOAT_EQ(top_left.y, 1.0f);
    EXPECT_FLOAT_EQ(bottom_right.x, 1.0f);
    EXPECT_FLOAT_EQ(bottom_right.y, -1.0f);
}

TEST(ViewTransforms, CameraMatrixIsTheProjectionAtTheWindowsAspectTimesTheView) {
    CameraPose pose;
    pose.z = 4.0f;
    pose.pitch = 30.0f;
    const glm::mat4 want = projectionMatrix(pose, 2.0f) * viewMatrix(pose);
    const glm::mat4 got = cameraMatrix(pose, 200, 100);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(got[c][r], want[c][r]);
    // A window of no height is taken as one row high rather than divided by.
    const glm::mat4 flat = cameraMatrix(pose, 200, 0), one_row = projectionMatrix(pose, 200.0f) * viewMatrix(pose);
    EXPECT_FLOAT_EQ(flat[0][0], one_row[0][0]);
}

// An 80 x 60 image whose every third pixel has a point on its ray (f = 90, centre (40, 30)), at
// depths 4 to 6 m, as stereo gives them: each point knows its pixel (i, j).
Scene pinholeScene() {
    Scene scene;
    scene.image = Image(80, 60, 255);
    for (int i = 0; i < 60; i += 3)
        for (int j = 0; j < 80; j += 3) {
            const float z = 4.0f + 2.0f * static_cast<float>(i * 80 + j) / (60 * 80);
            Point p;
            p.x = (static_cast<float>(j) - 40.0f) / 90.0f * z;
            p.y = (static_cast<float>(i) - 30.0f) / 90.0f * z;
            p.z = z;
            p.i = i;
            p.j = j;
            scene.points.push_back(p);
        }
    return scene;
}

// Window pixel (origin top left) and depth of clip-space point c in a width x height viewport.
glm::vec3 toWindow(const glm::vec4& c, int width, int height) {
    const glm::vec3 ndc = glm::vec3(c) / c.w;
    return {(ndc.x + 1.0f) * 0.5f * width, (1.0f - ndc.y) * 0.5f * height, ndc.z};
}

// The 2D overlay's matrix puts every point of the cloud on the window position of its own pixel's
// centre, zoomed and panned as the image is, with depth in range and nearer points in front.
TEST(ViewTransforms, ThePinholeMatrixPutsEachPointOnItsOwnPixel) {
    const Scene scene = pinholeScene();
    const PinholeModel camera = estimatePinhole(scene);
    ASSERT_TRUE(camera.valid);
    const int width = 333, height = 200;  // wider than the image: it sits in a margin
    for (const ImageView& view : {ImageView{}, ImageView{3.0f, 0.1f, -0.2f}}) {
        const ImagePlacement image = placeImage(80, 60, width, height, view);
        const glm::mat4 m = pinholeMatrix(camera, image, width, height, depthRangeOf(scene.points));
        float worst = 0.0f;
        for (const Point& p : scene.points) {
            const glm::vec3 got = toWindow(m * glm::vec4(p.x, p.y, p.z, 1.0f), width, height);
            const WindowPoint want = image.toWindow(static_cast<float>(p.j) + 0.5f, static_cast<float>(p.i) + 0.5f);
            worst = std::max({worst, std::abs(got.x - want.x), std::abs(got.y - want.y)});
            EXPECT_GT(got.z, -1.0f);
            EXPECT_LT(got.z, 1.0f);
        }
        // An image pixel spans 200 / 60 = 3.3 window pixels at zoom 1, 10 at zoom 3.
        EXPECT_LT(worst, 0.5f) << "zoom " << view.zoom;
    }
    // Depth grows with z: a nearer point draws over a farther one on the same ray.
    const glm::mat4 m = pinholeMatrix(camera, placeImage(80, 60, width, height), width, height, {1.0f, 20.0f});
    EXPECT_LT(toWindow(m * glm::vec4(0, 0, 2, 1), width, height).z, toWindow(m * glm::vec4(0, 0, 10, 1), width, height).z);
    EXPECT_NEAR(toWindow(m * glm::vec4(0, 0, 1, 1), width, height).z, -1.0f, 1e-5);
    EXPECT_NEAR(toWindow(m * glm::vec4(0, 0, 20, 1), width, height).z, 1.0f, 1e-5);
}

TEST(ViewTransforms, TheOverlaysDepthRangeSpansTheCloudWithRoom) {
    const Scene scene = pinholeScene();
    const DepthRange range = depthRangeOf(scene.points);
    EXPECT_FLOAT_EQ(range.near_m, 2.0f);  // half the nearest, 4 m
    EXPECT_GT(range.far_m, 2.0f * 5.9f);  // twice the farthest, just under 6 m
    EXPECT_LT(range.far_m, 12.0f);
    // Points behind the camera do not count; without any in front, the default.
    std::vector<Point> behind(3);
    for (Point& p : behind) p.z = -1.0f;
    EXPECT_FLOAT_EQ(depthRangeOf(behind).near_m, DepthRange{}.near_m);
    EXPECT_FLOAT_EQ(depthRangeOf(behind).far_m, DepthRange{}.far_m);
}

TEST(ViewTransforms, APlacementFollowsTheImageViewsZoomAndPan) {
    const ImagePlacement fitted = placeImage(160, 120, 261, 120);
    const ImagePlacement zoomed = placeImage(160, 120, 261, 120, ImageView{2.0f, 0.25f, 0.0f});
    EXPECT_FLOAT_EQ(zoomed.sx, 2.0f * fitted.sx);
    EXPECT_FLOAT_EQ(zoomed.sy, 2.0f * fitted.sy);
    // The fitted centre (130, 60) moved a quarter of the fitted width, 40 px, right.
    const WindowPoint centre = zoomed.toWindow(80.0f, 60.0f);
    EXPECT_FLOAT_EQ(centre.x, 50.0f + 80.0f + 40.0f);
    EXPECT_FLOAT_EQ(centre.y, 60.0f);
}

TEST(ViewTransforms, ToGlmKeepsTheCoordinates) {
    const glm::vec3 v = toGlm(Eigen::Vector3d(1.5, -2.0, 3.25));
    EXPECT_FLOAT_EQ(v.x, 1.5f);
    EXPECT_FLOAT_EQ(v.y, -2.0f);
    EXPECT_FLOAT_EQ(v.z, 3.25f);
}

}  // namespace
}  // namespace landsite
