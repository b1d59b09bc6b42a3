#pragma once
// What the pixel tests share: a picture read back from the offscreen framebuffer, 8-bit colours
// and how near two are, and a fixture holding an EGL context (skipping, saying why, on a machine
// with no EGL at all) for the tests of one render pass at a time.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "common/SkipOrFail.h"

#include "landsite/headless/OffscreenContext.h"
#include "landsite/render/ColorMap.h"

namespace landsite::test {

struct Rgb8 {
    int r, g, b;
};

class Picture {
public:
    Picture(std::vector<std::uint8_t> rgb, int width, int height)
        : rgb_(std::move(rgb)), width_(width), height_(height) {}
    Rgb8 at(int x, int y) const {
        const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
        return {rgb_[k], rgb_[k + 1], rgb_[k + 2]};
    }
    const std::vector<std::uint8_t>& bytes() const { return rgb_; }

private:
    std::vector<std::uint8_t> rgb_;
    int width_, height_;
};

inline constexpr Rgb8 kBlack{0, 0, 0};
inline constexpr Rgb8 kGrey{128, 128, 128};

inline Rgb8 toRgb8(const Rgba& c) {
    return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
            static_cast<int>(std::lround(c.b * 255))};
}

inline ::testing::AssertionResult near(Rgb8 got, Rgb8 want, int tolerance) {
    if (std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance &&
        std::abs(got.b - want.b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << got.r << "," << got.g << "," << got.b << "), want ("
                                         << want.r << "," << want.g << "," << want.b << ") within " << tolerance;
}

// One offscreen context per test, for drawing with one pass and reading the picture back.
class PassTest : public ::testing::Test {
protected:
    void SetUp() override {
        try {
            context_ = std::make_unique<OffscreenContext>(OffscreenOptions{160, 120, 0});
        } catch (const EglUnavailable& e) {
            LANDSITE_SKIP_OR_FAIL("no EGL on this machine: " << e.what());
        }
    }

    // A width x height framebuffer, bound, cleared to `background` and the far depth, with the
    // state the renderer sets before its passes (Renderer::draw).
    void clear(int width, int height, Rgb8 background) {
        context_->resize(width, height);
        glViewport(0, 0, width, height);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }

    Picture readBack() { return Picture(context_->readRgb(), context_->width(), context_->height()); }

    std::unique_ptr<OffscreenContext> context_;
};

}  // namespace landsite::test
