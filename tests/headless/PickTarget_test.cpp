// Picking's id buffer on its own: the passes draw cell ids into it around a click, and what is
// read back names the cell under the pixel, or nothing over bare background.
#include "PickTarget.h"

#include "CellQuadPass.h"
#include "PixelTest.h"
#include "common/TwoCellView.h"
#include "PointPass.h"

namespace landsite {
namespace {

// A 40 x 20 image of two 20 x 20 cells.
Scene twoCellImage() {
    Scene scene;
    scene.image = Image(40, 20);
    return scene;
}

class PickTargetTest : public test::PassTest {
protected:
    void SetUp() override {
        PassTest::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        buffers_ = std::make_unique<SceneBuffers>(scene_, 1, 2);
        cells_ = std::make_unique<CellQuadPass>(std::nullopt);
        target_ = std::make_unique<PickTarget>();
    }

    // The id nearest window pixel (x, y) of the 2D view of twoCellView(20) in a width x 20 window.
    std::uint32_t idIn2D(int width, int x, int y) {
        const SavedTargets saved;
        const PickWindow around = pickWindowAround(x, y, 0, width, 20);
        target_->bind(width, 20, around);
        cells_->drawImage(test::twoCellView(20), ViewState{}, placeImage(40, 20, width, 20), *buffers_,
                          windowProjection(width, 20), PassOutput::CellIds);
        return nearestPickId(target_->read(around), around);
    }

    // Made in SetUp, once the context is current.
    Scene scene_ = twoCellImage();
    std::unique_ptr<SceneBuffers> buffers_;
    std::unique_ptr<CellQuadPass> cells_;
    std::unique_ptr<PickTarget> target_;
};

TEST_F(PickTargetTest, TheIdReadIsThatOfTheCellUnderThePixel) {
    EXPECT_EQ(idIn2D(40, 10, 10), 1u);
    EXPECT_EQ(idIn2D(40, 19, 0), 1u);
    EXPECT_EQ(idIn2D(40, 20, 0), 2u);
    EXPECT_EQ(idIn2D(40, 39, 19), 2u);
}

TEST_F(PickTargetTest, BareBackgroundReadsAsNoCell) {
    // In a wider window the image is centred, 10 pixels of margin either side.
    EXPECT_EQ(idIn2D(60, 5, 10), 0u);
    EXPECT_EQ(idIn2D(60, 15, 10), 1u);
    EXPECT_EQ(idIn2D(60, 55, 10), 0u);
    EXPECT_EQ(idIn2D(60, 49, 10), 2u);
    EXPECT_EQ(idIn2D(60, 50, 10), 0u);
}

TEST_F(PickTargetTest, TheFramebufferAndViewportArePutBack) {
    context_->resize(30, 30);
    glViewport(0, 0, 30, 30);
    idIn2D(40, 10, 10);
    GLint bound = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(static_cast<unsigned>(bound), context_->framebuffer());
    EXPECT_EQ(viewport[2], 30);
    EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
}

TEST_F(PickTargetTest, InThreeDAPointIsFoundWithinTheRadius) {
    Scene scene;
    scene.image = Image(2, 1);
    Point p;
    p.z = 2.0f;
    p.j = 1;  // cell 1
    scene.points = {p};
    const SceneBuffers one_point(scene, 1, 2);
    scene.points.clear();
    const SceneBuffers no_points(scene, 1, 2);
    const PointPass points(std::nullopt);
    const glm::mat4 mvp = cameraMatrix(CameraPose{}, 160, 120);
    auto idAt = [&](const SceneBuffers& buffers, int x, int y) {
        const SavedTargets saved;
        const PickWindow around = pickWindowAround(x, y, kPickRadius3D, 160, 120);
        target_->bind(160, 120, around);
        glEnable(GL_DEPTH_TEST);
        points.drawCloud(buffers, mvp, 1.0f, 0, PassOutput::CellIds);
        glDisable(GL_DEPTH_TEST);
        return nearestPickId(target_->read(around), around);
    };
    // The point straight ahead lands on pixel (80, 60).
    EXPECT_EQ(idAt(one_point, 80, 60), 2u);
    EXPECT_EQ(idAt(one_point, 82, 58), 2u);
    EXPECT_EQ(idAt(one_point, 90, 60), 0u);
    // What an earlier pick drew there is cleared: with the point gone, nothing is found.
    EXPECT_EQ(idAt(no_points, 80, 60), 0u);
}

}  // namespace
}  // namespace landsite
