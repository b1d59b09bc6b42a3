#include "landsite/headless/OffscreenContext.h"

#include <memory>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "common/SkipOrFail.h"

namespace landsite {
namespace {

// Makes a context or skips the test when this machine has no EGL at all.
#define MAKE_CONTEXT_OR_SKIP(var, ...)                                      \
    std::unique_ptr<OffscreenContext> var;                                  \
    try {                                                                   \
        var = std::make_unique<OffscreenContext>(OffscreenOptions{__VA_ARGS__}); \
    } catch (const EglUnavailable& e) {                                     \
        LANDSITE_SKIP_OR_FAIL("no EGL on this machine: " << e.what());    \
    }

TEST(OffscreenContext, GivesACoreContextOfAtLeast33) {
    MAKE_CONTEXT_OR_SKIP(context, 64, 32, 0);
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(context->glRenderer().empty());
}

TEST(OffscreenContext, ReadsBackWhatWasDrawnTopRowFirst) {
    for (int samples : {0, 4}) {
        MAKE_CONTEXT_OR_SKIP(context, 8, 6, samples);
        glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        // Paint the top two rows red with a scissored clear (GL rows count from the bottom).
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 4, 8, 2);
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        const std::vector<std::uint8_t> rgb = context->readRgb();
        ASSERT_EQ(rgb.size(), 8u * 6u * 3u);
        EXPECT_EQ(rgb[0], 255) << "samples " << samples;   // top-left is red
        EXPECT_EQ(rgb[2], 0);
        const std::size_t bottom = (5 * 8 + 7) * 3;  // bottom-right is blue
        EXPECT_EQ(rgb[bottom + 0], 0);
        EXPECT_EQ(rgb[bottom + 2], 255);
    }
}

TEST(OffscreenContext, ResizeChangesTheReadBackSize) {
    MAKE_CONTEXT_OR_SKIP(context, 16, 16, 4);
    context->resize(30, 10);
    EXPECT_EQ(context->width(), 30);
    EXPECT_EQ(context->height(), 10);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const std::vector<std::uint8_t> rgb = context->readRgb();
    ASSERT_EQ(rgb.size(), 30u * 10u * 3u);
    EXPECT_EQ(rgb[rgb.size() - 2], 255);
}

TEST(OffscreenContext, ReadsRowsTopFirstOrAsGlHoldsThem) {
    MAKE_CONTEXT_OR_SKIP(context, 4, 6, 0);
    // Red over the bottom two rows of GL's framebuffer (y from the bottom), black above.
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 4, 2);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const std::size_t row = 4 * 3;
    const std::vector<std::uint8_t> top = context->readRgb();
    const std::vector<std::uint8_t> bottom = context->readRgb(RowOrder::BottomFirst);
    ASSERT_EQ(top.size(), 6 * row);
    ASSERT_EQ(bottom.size(), 6 * row);
    EXPECT_EQ(top[0], 0) << "the picture's top row is black";
    EXPECT_EQ(top[5 * row], 255) << "its last row red";
    EXPECT_EQ(bottom[0], 255) << "GL's first row is the bottom one";
    EXPECT_EQ(bottom[5 * row], 0);
}

TEST(OffscreenContext, TwoContextsLiveSideBySide) {
    MAKE_CONTEXT_OR_SKIP(a, 4, 4, 0);
    MAKE_CONTEXT_OR_SKIP(b, 4, 4, 0);
    a->bind();
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    b->bind();
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    b.reset();  // destroying one must leave the other working
    EXPECT_EQ(a->readRgb()[0], 255);
}

TEST(OffscreenContext, OptionsOutOfRangeAreRejected) {
    EXPECT_THROW(OffscreenOptions({0, 10, 0}).check(), OptionsError);
    EXPECT_THROW(OffscreenOptions({10, 20000, 0}).check(), OptionsError);
    EXPECT_THROW(OffscreenOptions({10, 10, 17}).check(), OptionsError);
    EXPECT_NO_THROW(OffscreenOptions({10, 10, 4}).check());
}

}  // namespace
}  // namespace landsite
