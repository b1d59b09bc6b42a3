#include "ViewTransforms.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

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

TEST(ViewTransforms, ToGlmKeepsTheCoordinates) {
    const glm::vec3 v = toGlm(Eigen::Vector3d(1.5, -2.0, 3.25));
    EXPECT_FLOAT_EQ(v.x, 1.5f);
    EXPECT_FLOAT_EQ(v.y, -2.0f);
    EXPECT_FLOAT_EQ(v.z, 3.25f);
}

}  // namespace
}  // namespace landsite
