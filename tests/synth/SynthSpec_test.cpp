#include "landsite/synth/SynthSpec.h"

#include <functional>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "common/OptionsErrorOf.h"

#include "landsite/core/Error.h"
#include "landsite/synth/StereoCamera.h"
#include "landsite/synth/SurfaceLabel.h"

namespace landsite {
namespace {

TEST(SynthSpec, DefaultsAreTheThesisCamera) {
    const SynthSpec spec;
    EXPECT_NO_THROW(spec.check());
    EXPECT_DOUBLE_EQ(spec.camera_height_m, 2.44);
    EXPECT_DOUBLE_EQ(spec.tilt_deg, 15.89);
    EXPECT_DOUBLE_EQ(spec.noise_px, 0.15);
    EXPECT_DOUBLE_EQ(spec.max_depth_m, 5.0);
    const StereoCamera camera = StereoCamera::bumblebee2();
    EXPECT_NO_THROW(camera.check());
    EXPECT_DOUBLE_EQ(camera.focal_px, 493.0);
    EXPECT_DOUBLE_EQ(camera.cx, 319.5);
    EXPECT_DOUBLE_EQ(camera.cy, 239.5);
    EXPECT_DOUBLE_EQ(StereoCamera::bumblebee2(1280, 960).focal_px, 986.0);
}

TEST(SynthSpec, CheckNamesTheFlagOrWhatIsWrong) {
    const std::vector<std::pair<std::function<void(SynthSpec&)>, std::string>> bad = {
        {[](SynthSpec& s) { s.width = 640; }, "--size: give both the width and the height"},
        {[](SynthSpec& s) { s.width = -4, s.height = -3; }, "--size: image size"},
        {[](SynthSpec& s) { s.noise_px = -0.1; }, "--noise"},
        {[](SynthSpec& s) { s.dropout = 1.0; }, "dropout"},
        {[](SynthSpec& s) { s.low_texture_fraction = -0.5; }, "low-texture"},
        {[](SynthSpec& s) { s.camera_height_m = 0.0; }, "--height"},
        {[](SynthSpec& s) { s.max_depth_m = 0.0; }, "--max-depth"},
        {[](SynthSpec& s) { s.focal_px = -1.0; }, "--focal"},
        {[](SynthSpec& s) { s.tilt_deg = 90.0; }, "--tilt"},
        {[](SynthSpec& s) { s.scene = SynthSceneKind::Large; }, "--points: the large scene"},
        {[](SynthSpec& s) { s.points = -1; }, "--points"},
        {[](SynthSpec& s) { s.baseline_m = 0.0; }, "--baseline"},
        {[](SynthSpec& s) { s.pallet_width_m = 0.0; }, "pallet size"},
        {[](SynthSpec& s) { s.holes.push_back({0.5, 0.5, 0.0}); }, "--hole"},
        {[](SynthSpec& s) { s.ground_tilt_deg = 85.0; }, "--ground-tilt"},
        {[](SynthSpec& s) { s.camera_pitch_deg = 91.0; }, "--camera-pitch"},
        {[](SynthSpec& s) { s.camera_pitch_deg = -1.0; }, "--camera-pitch"},
    };
    for (const auto& [change, words] : bad) {
        SynthSpec spec;
        change(spec);
        const std::string message = test::optionsErrorOf([&] { spec.check(); });
        EXPECT_NE(message.find(words), std::string::npos) << words << ": " << message;
    }
}

TEST(StereoCamera, CheckNamesTheFlag) {
    const std::vector<std::pair<std::function<void(StereoCamera&)>, std::string>> bad = {
        {[](StereoCamera& c) { c.width = 0; }, "--size"},
        {[](StereoCamera& c) { c.focal_px = 0; }, "--focal"},
        {[](StereoCamera& c) { c.baseline_m = -0.1; }, "--baseline"},
    };
    for (const auto& [change, flag] : bad) {
        StereoCamera camera;
        camera.width = 640;
        camera.height = 480;
        camera.focal_px = 493;
        camera.baseline_m = 0.12;
        ASSERT_NO_THROW(camera.check());
        change(camera);
        const std::string message = test::optionsErrorOf([&] { camera.check(); });
        EXPECT_TRUE(test::namesFlagFirst(message, flag)) << flag << ": " << message;
    }
}

TEST(SynthSpec, SceneNamesRoundTrip) {
    for (SynthSceneKind k : {SynthSceneKind::Pallet, SynthSceneKind::Obstacles, SynthSceneKind::Holes,
                             SynthSceneKind::Large, SynthSceneKind::Overhang, SynthSceneKind::Road})
        EXPECT_EQ(parseSynthSceneKind(toString(k)), k);
    EXPECT_STREQ(toString(SynthSceneKind::Overhang), "overhang");
    EXPECT_STREQ(toString(SynthSceneKind::Road), "road");
    EXPECT_THROW(parseSynthSceneKind("palette"), OptionsError);
}

TEST(SurfaceLabel, NamesAndNumbersAreFixed) {
    EXPECT_EQ(static_cast<int>(SurfaceLabel::None), 0);
    EXPECT_EQ(static_cast<int>(SurfaceLabel::Hole), 8);
    std::set<std::string> names;
    for (int k = 0; k < kSurfaceLabelCount; ++k) names.insert(toString(static_cast<SurfaceLabel>(k)));
    EXPECT_EQ(names.size(), static_cast<std::size_t>(kSurfaceLabelCount)) << "one name a label";
    EXPECT_EQ(names.count("unknown"), 0u);
    EXPECT_STREQ(toString(SurfaceLabel::Barrel), "barrel");
    EXPECT_STREQ(toString(static_cast<SurfaceLabel>(kSurfaceLabelCount)), "unknown");
}

}  // namespace
}  // namespace landsite
