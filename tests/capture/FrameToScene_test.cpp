// The frame-to-scene step that `landsite capture` and the viewer share: pairs through the stereo
// pipeline with the right calibration, data sets as they are, a clear error without a calibration.
#include "landsite/capture/FrameToScene.h"

#include <gtest/gtest.h>

#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

SimRigOptions smallRig() {
    SimRigOptions o;
    o.width = 160;
    o.height = 120;
    o.supersample = 1;
    return o;
}

// A camera that knows no calibration of its own.
class UncalibratedSource : public FrameSource {
public:
    std::optional<StereoFrame> next() override { return std::nullopt; }
    std::string describe() const override { return "test camera"; }
};

TEST(FrameToScene, APairGoesThroughTheStereoPipelineWithTheSourcesCalibration) {
    SimRigFrameSource source(smallRig());
    const std::optional<StereoFrame> frame = source.next();
    ASSERT_TRUE(frame);
    FrameToScene to_scene(StereoOptions{});
    const FrameToScene::Result r = to_scene.convert(*frame, source);
    EXPECT_EQ(r.scene.width(), 160);
    EXPECT_EQ(r.scene.height(), 120);
    EXPECT_EQ(r.scene.timestamp, frame->timestamp);
    ASSERT_GT(r.scene.points.size(), 1000u);
    EXPECT_GT(r.times.match_ms, 0.0);
    // The rig looks straight down from 2.44 m: the ground is about that far away.
    double z_sum = 0;
    for (const Point& p : r.scene.points) z_sum += p.z;
    EXPECT_NEAR(z_sum / r.scene.points.size(), 2.44, 0.5);
}

TEST(FrameToScene, ADataSetFrameIsTakenAsItIs) {
    auto scene = std::make_shared<Scene>();
    scene->points.push_back(Point{1.0f, 2.0f, 3.0f});
    StereoFrame frame;
    frame.scene = scene;
    UncalibratedSource source;
    FrameToScene to_scene(StereoOptions{});
    const FrameToScene::Result r = to_scene.convert(frame, source);
    ASSERT_EQ(r.scene.points.size(), 1u);
    EXPECT_FLOAT_EQ(r.scene.points[0].z, 3.0f);
    EXPECT_DOUBLE_EQ(r.times.match_ms, 0.0);
}

TEST(FrameToScene, APairWithoutAnyCalibrationAsksForCalib) {
    SimRigFrameSource rig(smallRig());
    const std::optional<StereoFrame> frame = rig.next();
    ASSERT_TRUE(frame);
    UncalibratedSource source;
    FrameToScene to_scene(StereoOptions{});
    try {
        to_scene.convert(*frame, source);
        FAIL() << "converted a pair without a calibration";
    } catch (const OptionsError& e) {
        EXPECT_NE(std::string(e.what()).find("--calib"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("test camera"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace landsite
