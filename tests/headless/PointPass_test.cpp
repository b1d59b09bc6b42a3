// The cloud's points drawn alone, read back where the camera puts them.
#include "PointPass.h"

#include "PixelTest.h"
#include "ViewTransforms.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

using test::kBlack;
constexpr int kW = 160, kH = 120;

// A red point in cell 0 straight ahead and a blue one in cell 1 to its right, 2 m away.
Scene twoPoints() {
    Scene scene;
    scene.image = Image(2, 1);
    Point red;
    red.z = 2.0f;
    red.r = 255;
    Point blue;
    blue.x = 0.3f;
    blue.z = 2.0f;
    blue.j = 1;
    blue.b = 255;
    scene.points = {red, blue};
    return scene;
}

// The pass over twoPoints() seen from the default pose, `draw` drawing with it on black.
class PointPassTest : public test::PassTest {
protected:
    template <typename Draw>
    void drawAndReadBack(Draw draw) {
        const SceneBuffers buffers(twoPoints(), 1, 2);
        const PointPass pass(std::nullopt);
        clear(kW, kH, kBlack);
        draw(pass, buffers, mvp_);
        const test::Picture pic = readBack();
        red_ = atPoint(pic, 0.0f);
        blue_ = atPoint(pic, 0.3f);
        between_ = pic.at((windowX(0.0f) + windowX(0.3f)) / 2, windowY());
    }

    Rgb8 red_{}, blue_{}, between_{};  // what is at the red point, the blue one, and between them

private:
    // Where the camera puts (x, 0, 2) in the window, in whole pixels.
    int windowX(float x) const {
        const glm::vec4 c = mvp_ * glm::vec4(x, 0.0f, 2.0f, 1.0f);
        return static_cast<int>((c.x / c.w * 0.5f + 0.5f) * kW);
    }
    int windowY() const {
        const glm::vec4 c = mvp_ * glm::vec4(0.0f, 0.0f, 2.0f, 1.0f);
        return static_cast<int>((0.5f - c.y / c.w * 0.5f) * kH);
    }
    Rgb8 atPoint(const test::Picture& pic, float x) const { return pic.at(windowX(x), windowY()); }

    const glm::mat4 mvp_ = cameraMatrix(CameraPose{}, kW, kH);
};

TEST_F(PointPassTest, TheCloudsPointsAreDrawnInTheirColoursWhereTheCameraPutsThem) {
    drawAndReadBack([](const PointPass& pass, const SceneBuffers& buffers, const glm::mat4& mvp) {
        pass.drawCloud(buffers, mvp, 5.0f, 0, PassOutput::Colours);
    });
    EXPECT_TRUE(near(red_, {255, 0, 0}, 1));
    EXPECT_TRUE(near(blue_, {0, 0, 255}, 1));
    EXPECT_TRUE(near(between_, kBlack, 0));
}

TEST_F(PointPassTest, OnlyTheListedCellsPointsAreDrawn) {
    drawAndReadBack([](const PointPass& pass, const SceneBuffers& buffers, const glm::mat4& mvp) {
        const std::vector<int> cell1 = {1, 5};  // 5: not a cell of this grid, passed over
        pass.drawCells(buffers, mvp, 5.0f, cell1);
    });
    EXPECT_TRUE(near(red_, kBlack, 0));
    EXPECT_TRUE(near(blue_, {0, 0, 255}, 1));
}

TEST_F(PointPassTest, APointBudgetOfOneDrawsTheFirstPointOnly) {
    drawAndReadBack([](const PointPass& pass, const SceneBuffers& buffers, const glm::mat4& mvp) {
        pass.drawCloud(buffers, mvp, 5.0f, 1, PassOutput::Colours);
    });
    EXPECT_TRUE(near(red_, {255, 0, 0}, 1));  // cell 0's point comes first in the buffer
    EXPECT_TRUE(near(blue_, kBlack, 0));
}

}  // namespace
}  // namespace landsite
