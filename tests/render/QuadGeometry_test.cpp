#include "QuadGeometry.h"

#include <gtest/gtest.h>

#include "common/TwoCellView.h"

namespace landsite {
namespace {

constexpr Rgba kRed{1.0f, 0.0f, 0.0f, 1.0f};
constexpr Rgba kGreen{0.0f, 1.0f, 0.0f, 0.5f};

// Two cells side by side tiling a 4 x 2 image, 2 x 2 pixels each.
ViewModel twoCells() { return test::twoCellView(2, kRed, kGreen); }

TEST(QuadGeometry, AppendQuadGivesTwoTrianglesOfTheCornersInOrder) {
    std::vector<QuadVertex> out;
    const std::array<glm::vec3, 4> corner = {glm::vec3(0, 0, 1), glm::vec3(2, 0, 1), glm::vec3(2, 3, 1),
                                             glm::vec3(0, 3, 1)};
    const std::array<glm::vec2, 4> uv = {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)};
    appendQuad(out, corner, uv, kGreen, 0.25f, 7);
    ASSERT_EQ(out.size(), 6u);
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int k = 0; k < 6; ++k) {
        EXPECT_FLOAT_EQ(out[k].position[0], corner[order[k]].x);
        EXPECT_FLOAT_EQ(out[k].position[1], corner[order[k]].y);
        EXPECT_FLOAT_EQ(out[k].position[2], 1.0f);
        EXPECT_FLOAT_EQ(out[k].uv[0], uv[order[k]].x);
        EXPECT_FLOAT_EQ(out[k].uv[1], uv[order[k]].y);
        EXPECT_FLOAT_EQ(out[k].local[0], uv[order[k]].x);  // local runs 0..1 across the quad as uv does here
        EXPECT_FLOAT_EQ(out[k].local[1], uv[order[k]].y);
        EXPECT_FLOAT_EQ(out[k].color[1], 1.0f);
        EXPECT_FLOAT_EQ(out[k].color[3], 0.5f);
        EXPECT_FLOAT_EQ(out[k].strength, 0.25f);
        EXPECT_EQ(out[k].id, 7u);
    }
}

TEST(QuadGeometry, CellsThatTileTheImageAreItsOnlyQuadsInWindowPixels) {
    const ViewModel model = twoCells();
    ViewState view;
    view.tint_opacity = 0.8f;
    std::vector<QuadVertex> out(3);  // stale content is cleared
    buildImageQuads(out, model, view, placeImage(4, 2, 8, 8));  // scale 2, 2 rows of margin above
    ASSERT_EQ(out.size(), 12u);
    // Cell 1's far corner (image (4, 2)) is window (8, 2 + 4), texture (1, 1).
    EXPECT_FLOAT_EQ(out[6 + 2].position[0], 8.0f);
    EXPECT_FLOAT_EQ(out[6 + 2].position[1], 6.0f);
    EXPECT_FLOAT_EQ(out[6 + 2].uv[0], 1.0f);
    EXPECT_FLOAT_EQ(out[6 + 2].uv[1], 1.0f);
    EXPECT_FLOAT_EQ(out[6].position[0], 4.0f);  // its first corner, image (2, 0)
    EXPECT_FLOAT_EQ(out[6].position[1], 2.0f);
    EXPECT_FLOAT_EQ(out[6].uv[0], 0.5f);
    EXPECT_EQ(out[0].id, 1u);
    EXPECT_EQ(out[6].id, 2u);
    // The tint's strength is the view's opacity times the fill's alpha.
    EXPECT_FLOAT_EQ(out[0].strength, 0.8f);
    EXPECT_FLOAT_EQ(out[6].strength, 0.4f);
    EXPECT_FLOAT_EQ(out[0].color[0], 1.0f);
}

TEST(QuadGeometry, TheWholeImageGoesUnderCellsThatLeaveSomeOfItBare) {
    ViewModel model = twoCells();
    model.cells[1].pixels = {2, 2, 0, 2};  // empty: no quad, and the image shows there
    std::vector<QuadVertex> out;
    buildImageQuads(out, model, ViewState{}, placeImage(4, 2, 4, 2));
    ASSERT_EQ(out.size(), 12u);
    EXPECT_EQ(out[0].id, 0u);  // the image, untinted, no cell
    EXPECT_FLOAT_EQ(out[0].strength, 0.0f);
    EXPECT_FLOAT_EQ(out[2].position[0], 4.0f);
    EXPECT_FLOAT_EQ(out[2].position[1], 2.0f);
    EXPECT_FLOAT_EQ(out[2].uv[0], 1.0f);
    EXPECT_EQ(out[6].id, 1u);
}

TEST(QuadGeometry, ASelectedCellKeepsItsTintAndIsFramed) {
    ViewModel model = twoCells();
    model.cells[1].selected = true;
    ViewState view;
    view.tint_opacity = 0.0f;  // the tint off: the frame still shows
    std::vector<QuadVertex> out;
    buildImageQuads(out, model, view, placeImage(4, 2, 4, 2));
    ASSERT_EQ(out.size(), 12u);
    EXPECT_FLOAT_EQ(out[0].frame, 0.0f);
    EXPECT_FLOAT_EQ(out[6].frame, kSelectionFramePx);
    EXPECT_FLOAT_EQ(out[6].strength, 0.0f);
    // Its colour is its colour mode's, not the selection's: the verdict under it still reads.
    EXPECT_FLOAT_EQ(out[6].color[0], model.cells[1].fill.r);
    EXPECT_FLOAT_EQ(out[6].color[1], model.cells[1].fill.g);
    EXPECT_FLOAT_EQ(out[6].color[2], model.cells[1].fill.b);
    view.tint_opacity = 0.5f;
    buildImageQuads(out, model, view, placeImage(4, 2, 4, 2));
    EXPECT_FLOAT_EQ(out[6].strength, out[0].strength * model.cells[1].fill.a / model.cells[0].fill.a);
}

TEST(QuadGeometry, TopPicksTintTheirCellsHalfAsStrongAgain) {
    ViewModel model = twoCells();
    model.cells[0].pick_rank = 1;
    ViewState view;
    view.color = ColorMode::TopPicks;
    view.tint_opacity = 0.5f;
    std::vector<QuadVertex> out;
    buildImageQuads(out, model, view, placeImage(4, 2, 4, 2));
    EXPECT_FLOAT_EQ(out[0].strength, 0.75f);
    EXPECT_FLOAT_EQ(out[6].strength, 0.25f);  // no pick: as in any mode
    view.tint_opacity = 0.9f;
    buildImageQuads(out, model, view, placeImage(4, 2, 4, 2));
    EXPECT_FLOAT_EQ(out[0].strength, 1.0f);  // at most full
}

// Cell 0 a plane 2 m straight ahead of the default pose, facing it; cell 1 without a plane.
std::vector<CellResult> planeAhead(double rms_m) {
    std::vector<CellResult> cells(2);
    CellResult& c = cells[0];
    c.has_plane = true;
    c.rms_m = rms_m;
    c.normal = {0, 0, -1};
    c.centroid = {0, 0, 2};
    c.corners = {Eigen::Vector3d(-1, -1, 2), Eigen::Vector3d(1, -1, 2), Eigen::Vector3d(1, 1, 2),
                 Eigen::Vector3d(-1, 1, 2)};
    return cells;
}

// The cells' own corners as their patches.
std::vector<PlanePatch> cornersOf(const std::vector<CellResult>& cells) {
    std::vector<PlanePatch> patches;
    for (const CellResult& c : cells) patches.push_back({c.corners});
    return patches;
}

TEST(QuadGeometry, PlanesAreLiftedThreeRmsTowardsTheEye) {
    const ViewModel model = twoCells();
    const std::vector<CellResult> cells = planeAhead(0.01);
    const std::vector<int> which = {0, 1};
    std::vector<QuadVertex> out;
    buildPlaneQuads(out, model, cells, cornersOf(cells), which, true, CameraPose{});
    ASSERT_EQ(out.size(), 6u);  // cell 1 has no plane
    for (const QuadVertex& v : out) {
        EXPECT_NEAR(v.position[2], 2.0 - 0.03, 1e-6);
        EXPECT_EQ(v.id, 1u);
        EXPECT_FLOAT_EQ(v.strength, 1.0f);
        EXPECT_FLOAT_EQ(v.color[0], kRed.r);
    }
    EXPECT_FLOAT_EQ(out[2].position[0], 1.0f);
    EXPECT_FLOAT_EQ(out[2].position[1], 1.0f);
    // Seen from behind (the normal flipped) it still moves towards the eye.
    std::vector<CellResult> flipped = planeAhead(0.01);
    flipped[0].normal = {0, 0, 1};
    buildPlaneQuads(out, model, flipped, cornersOf(flipped), which, true, CameraPose{});
    EXPECT_NEAR(out[0].position[2], 2.0 - 0.03, 1e-6);
}

TEST(QuadGeometry, PlanesOfSelectedCellsTakeTheSelectionColourOnlyWhenTheSelectionShows) {
    ViewModel model = twoCells();
    model.cells[0].selected = true;
    const std::vector<CellResult> cells = planeAhead(0.0);
    const std::vector<int> which = {0};
    std::vector<QuadVertex> out;
    buildPlaneQuads(out, model, cells, cornersOf(cells), which, true, CameraPose{});
    ASSERT_EQ(out.size(), 6u);
    EXPECT_FLOAT_EQ(out[0].color[1], kSelectedColor.g);
    EXPECT_FLOAT_EQ(out[0].color[2], kSelectedColor.b);
    EXPECT_FLOAT_EQ(out[0].position[2], 2.0f);  // no RMS, no lift
    buildPlaneQuads(out, model, cells, cornersOf(cells), which, false, CameraPose{});
    EXPECT_FLOAT_EQ(out[0].color[0], kRed.r);
    EXPECT_FLOAT_EQ(out[0].color[2], kRed.b);
}

TEST(QuadGeometry, APlaneIsDrawnOverItsPatchNotItsCellsCorners) {
    const ViewModel model = twoCells();
    const std::vector<CellResult> cells = planeAhead(0.0);
    std::vector<PlanePatch> patches = cornersOf(cells);
    // Two runs of points: two quads, both of the cell.
    patches[0] = {{Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0.5, 0, 2), Eigen::Vector3d(0.5, 0.25, 2),
                   Eigen::Vector3d(0, 0.25, 2)},
                  {Eigen::Vector3d(0, 1, 2), Eigen::Vector3d(0.5, 1, 2), Eigen::Vector3d(0.5, 1.25, 2),
                   Eigen::Vector3d(0, 1.25, 2)}};
    const std::vector<int> which = {0};
    std::vector<QuadVertex> out;
    buildPlaneQuads(out, model, cells, patches, which, false, CameraPose{});
    ASSERT_EQ(out.size(), 12u);
    EXPECT_FLOAT_EQ(out[0].position[0], 0.0f);  // the order 0, 1, 2, 0, 2, 3 of appendQuad
    EXPECT_FLOAT_EQ(out[2].position[0], 0.5f);
    EXPECT_FLOAT_EQ(out[2].position[1], 0.25f);
    EXPECT_FLOAT_EQ(out[5].position[0], 0.0f);
    EXPECT_FLOAT_EQ(out[5].position[1], 0.25f);
    EXPECT_FLOAT_EQ(out[6].position[1], 1.0f);
    EXPECT_FLOAT_EQ(out[8].position[1], 1.25f);
    EXPECT_EQ(out[11].id, 1u);
}

}  // namespace
}  // namespace landsite
