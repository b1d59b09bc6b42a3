// The view's framebuffer under EGL: its samples within the driver's limit, a multisampled picture
// read back through its resolve buffer, a single-sample one directly, and a reallocation's size.
#include "landsite/render/MultisampledFramebuffer.h"

#include <algorithm>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "PixelTest.h"

namespace landsite {
namespace {

// The red of pixel (x, y) (GL's rows from the bottom) of `fbo`.
int redAt(unsigned fbo, int x, int y) {
    unsigned char rgba[4] = {0, 0, 0, 0};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return rgba[0];
}

using MultisampledFramebufferTest = test::PassTest;  // a current EGL context

TEST_F(MultisampledFramebufferTest, ResolvesSamplesIntoAPictureThatCanBeRead) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    for (const int asked : {0, 4, 64}) {
        MultisampledFramebuffer fb;
        ASSERT_TRUE(fb.allocate(12, 10, asked, true)) << asked;
        EXPECT_EQ(fb.width(), 12);
        EXPECT_EQ(fb.height(), 10);
        EXPECT_EQ(fb.samples(), std::min<int>(asked, max_samples)) << "clamped to the driver's limit";
        // Left half red, right half black, drawn into the (multisampled) draw buffer.
        glBindFramebuffer(GL_FRAMEBUFFER, fb.drawFramebuffer());
        glViewport(0, 0, 12, 10);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 6, 10);
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        const unsigned picture = fb.resolve();
        if (fb.samples() == 0)
            EXPECT_EQ(picture, fb.drawFramebuffer()) << "nothing to resolve";
        else
            EXPECT_NE(picture, fb.drawFramebuffer());
        EXPECT_EQ(redAt(picture, 2, 5), 255) << asked;
        EXPECT_EQ(redAt(picture, 9, 5), 0) << asked;
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << asked;
    }
}

TEST_F(MultisampledFramebufferTest, ReallocatingTakesTheNewSize) {
    MultisampledFramebuffer fb;
    ASSERT_TRUE(fb.allocate(8, 8, 4, false));
    ASSERT_TRUE(fb.allocate(20, 3, 4, false));
    GLint width = 0;
    glBindFramebuffer(GL_FRAMEBUFFER, fb.drawFramebuffer());
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                          &width);
    EXPECT_NE(width, 0) << "a colour buffer is attached";
    GLint rb = width, w = 0, h = 0;
    glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(rb));
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &h);
    EXPECT_EQ(w, 20);
    EXPECT_EQ(h, 3);
    EXPECT_EQ(fb.resolve(), fb.drawFramebuffer()) << "not resolvable: read through the blit to a window";
}

}  // namespace
}  // namespace landsite
