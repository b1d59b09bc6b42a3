// The nearest miss's blocking cells as triangles: two a mark, in window pixels through the image's
// placement for 2D (marks without pixels left out), the lifted corners as they are for 3D.
#include "MarkGeometry.h"

#include <gtest/gtest.h>

namespace landsite {
namespace {

ViewModel twoMarks() {
    ViewModel model;
    GroundMark seen;
    seen.color = kObstructionColor;
    seen.has_pixels = true;
    seen.pixels = {Eigen::Vector2d(10, 20), Eigen::Vector2d(14, 20), Eigen::Vector2d(14, 24), Eigen::Vector2d(10, 24)};
    seen.corners = {Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(0.05, 0, 3), Eigen::Vector3d(0.05, 0.05, 3),
                    Eigen::Vector3d(0, 0.05, 3)};
    GroundMark unseen = seen;  // behind the camera in 2D
    unseen.color = kUnseenColor;
    unseen.has_pixels = false;
    model.marks = {seen, unseen};
    return model;
}

TEST(MarkGeometry, TwoDMarksAreTwoTrianglesThroughThePixelCentresAsShown) {
    const ViewModel model = twoMarks();
    const ImagePlacement image = placeImage(100, 50, 200, 100);  // shown twice its size
    std::vector<MarkVertex> out;
    buildMarks2D(out, model, image);
    ASSERT_EQ(out.size(), 6u) << "the mark without pixels is left out";
    // Corners 0, 1, 2 then 0, 2, 3; pixel (x, y)'s centre at 2 (x + 0.5), 2 (y + 0.5).
    EXPECT_FLOAT_EQ(out[0].position[0], 21.0f);
    EXPECT_FLOAT_EQ(out[0].position[1], 41.0f);
    EXPECT_FLOAT_EQ(out[2].position[0], 29.0f);
    EXPECT_FLOAT_EQ(out[2].position[1], 49.0f);
    EXPECT_FLOAT_EQ(out[5].position[0], 21.0f);
    EXPECT_FLOAT_EQ(out[5].position[1], 49.0f);
    EXPECT_FLOAT_EQ(out[0].color[0], kObstructionColor.r);
    EXPECT_FLOAT_EQ(out[0].color[3], kMarkAlpha);
}

TEST(MarkGeometry, ThreeDMarksKeepTheirCorners) {
    std::vector<MarkVertex> out;
    buildMarks3D(out, twoMarks());
    ASSERT_EQ(out.size(), 12u);
    EXPECT_FLOAT_EQ(out[1].position[0], 0.05f);
    EXPECT_FLOAT_EQ(out[1].position[2], 3.0f);
    EXPECT_FLOAT_EQ(out[6].color[0], kUnseenColor.r);
}

}  // namespace
}  // namespace landsite
