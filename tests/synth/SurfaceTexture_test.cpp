#include "landsite/synth/SurfaceTexture.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/StandingObject.h"

namespace landsite::synth {
namespace {

const Eigen::Vector3d kUp(0, 0, -1);

// Mean absolute difference of neighbouring samples `step` metres apart along x on the object's
// top face, and the mean colour's brightness, over a strip of `count` samples.
struct Strip {
    double detail = 0;
    double brightness = 0;
};

Strip strip(const SurfaceTexture& texture, const SceneObject& object, double step, int count) {
    Strip s;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int k = 0; k <= count; ++k) {
        const Eigen::Vector3d p = object.centre + Eigen::Vector3d(-0.3 + k * step, 0.07, 0.0);
        const Eigen::Vector3d c = texture.colour(object, p, kUp);
        if (k > 0) s.detail += (c - previous).cwiseAbs().sum() / 3.0;
        s.brightness += c.mean();
        previous = c;
    }
    s.detail /= count;
    s.brightness /= count + 1;
    return s;
}

TEST(SurfaceTexture, GrainAddsDetailAtThePixelScaleAndKeepsTheColour) {
    for (const SurfaceLabel label : {SurfaceLabel::Ground, SurfaceLabel::Box, SurfaceLabel::Barrel}) {
        const SceneObject object = test::standingObject(label == SurfaceLabel::Ground ? 0 : 2, label,
                                                        label == SurfaceLabel::Ground ? "plane" : "box",
                                                        {0.2, -0.1, 2.0}, {1.0, 1.0, 0.0});
        const SurfaceTexture plain(11), grained(11, 0.006);
        // 3 mm apart: half the grain.
        const Strip a = strip(plain, object, 0.003, 200), b = strip(grained, object, 0.003, 200);
        EXPECT_GT(b.detail, a.detail + 4.0) << toString(label);
        EXPECT_NEAR(b.brightness, a.brightness, 0.08 * a.brightness) << toString(label);
    }
}

TEST(SurfaceTexture, ColourIsAFunctionOfThePoint) {
    const SceneObject box = test::standingObject(3, SurfaceLabel::Box, "box", {0, 0, 1.9}, {0.3, 0.3, 0.2});
    const SurfaceTexture a(5, 0.006), b(5, 0.006), other_seed(6, 0.006);
    const Eigen::Vector3d p(0.05, -0.02, 1.8);
    EXPECT_EQ(a.colour(box, p, kUp), b.colour(box, p, kUp));
    EXPECT_NE(a.colour(box, p, kUp), other_seed.colour(box, p, kUp));
    EXPECT_NE(a.colour(box, p, kUp), a.colour(box, p + Eigen::Vector3d(0.004, 0, 0), kUp));
}

}  // namespace
}  // namespace landsite::synth
