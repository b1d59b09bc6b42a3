// A texture drawn alone in window pixels: texel for texel at its place, blended by its alpha.
#include "WindowTexturePass.h"

#include "PixelTest.h"

namespace landsite {
namespace {

using test::near;
using test::Rgb8;

using test::kGrey;

class WindowTexturePassTest : public test::PassTest {};

TEST_F(WindowTexturePassTest, ARectangleShowsItsTexelsAtTheirAlpha) {
    const WindowTexturePass pass(std::nullopt);
    RgbaImage image(2, 1);
    image.fill(0, 0, 1, 1, Rgba{1.0f, 0.0f, 0.0f, 1.0f});  // opaque red
    image.fill(1, 0, 2, 1, Rgba{0.0f, 0.0f, 1.0f, 0.5f});  // half-transparent blue
    GLuint texture = 0;
    uploadWindowTexture(texture, image);
    ASSERT_NE(texture, 0u);
    std::vector<UiVertex> v;
    appendWindowRect(v, 10, 20, 40, 10, 0.0f, 1.0f);  // each texel 20 x 10 pixels
    clear(80, 40, kGrey);
    pass.draw(texture, v, 80, 40);
    const test::Picture pic = readBack();
    EXPECT_TRUE(near(pic.at(10, 20), {255, 0, 0}, 1));
    EXPECT_TRUE(near(pic.at(29, 29), {255, 0, 0}, 1));
    EXPECT_TRUE(near(pic.at(30, 25), {64, 64, 191}, 2));  // nearest filtering: no red bleeds in
    EXPECT_TRUE(near(pic.at(9, 25), kGrey, 0));
    EXPECT_TRUE(near(pic.at(50, 25), kGrey, 0));
    EXPECT_TRUE(near(pic.at(20, 30), kGrey, 0));
    glDeleteTextures(1, &texture);
}

TEST_F(WindowTexturePassTest, NoRectanglesDrawNothing) {
    const WindowTexturePass pass(std::nullopt);
    clear(80, 40, kGrey);
    pass.draw(0, {}, 80, 40);
    EXPECT_TRUE(near(readBack().at(40, 20), kGrey, 0));
}

}  // namespace
}  // namespace landsite
