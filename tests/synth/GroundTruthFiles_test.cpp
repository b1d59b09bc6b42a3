#include "landsite/synth/GroundTruthFiles.h"

#include <gtest/gtest.h>

#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

TEST(GroundTruthFiles, LabelPgmHoldsOneLabelPerPixel) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Holes;
    spec.width = 64;
    spec.height = 48;
    const SyntheticScene s = makeScene(spec);
    const std::string pgm = formatLabelPgm(s.truth);
    const std::string header = "P5\n64 48\n8\n";
    ASSERT_EQ(pgm.size(), header.size() + 64u * 48u);
    EXPECT_EQ(pgm.substr(0, header.size()), header);
    for (std::size_t k = 0; k < s.truth.labels.size(); ++k)
        ASSERT_EQ(static_cast<unsigned char>(pgm[header.size() + k]), static_cast<unsigned>(s.truth.labels[k]));
    // The holes scene shows both ground and holes.
    EXPECT_NE(pgm.find('\x01', header.size()), std::string::npos);
    EXPECT_NE(pgm.find('\x08', header.size()), std::string::npos);
}

TEST(GroundTruthFiles, TruthJsonDescribesCameraAndObjects) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Pallet;
    spec.tilt_deg = 21.29;
    spec.seed = 9;
    const SyntheticScene s = makeScene(spec);
    const nlohmann::json j = truthToJson(s.truth);
    EXPECT_EQ(j["schema"], "landsite.synth-truth/1");
    EXPECT_EQ(j["scene"], "pallet");
    EXPECT_EQ(j["seed"], 9);
    EXPECT_EQ(j["camera"]["width"], 640);
    EXPECT_DOUBLE_EQ(j["camera"]["focal_px"].get<double>(), 493.0);
    EXPECT_DOUBLE_EQ(j["camera"]["baseline_m"].get<double>(), 0.12);
    EXPECT_DOUBLE_EQ(j["camera_height_m"].get<double>(), 2.44);
    EXPECT_DOUBLE_EQ(j["disparity_units_per_px"].get<double>(), 256.0);
    EXPECT_EQ(j["point_count"].get<std::size_t>(), s.scene.points.size());
    EXPECT_EQ(j["labels"]["2"], "pallet");
    ASSERT_EQ(j["objects"].size(), 2u);
    EXPECT_EQ(j["objects"][0]["shape"], "plane");
    const auto& pallet = j["objects"][1];
    EXPECT_EQ(pallet["label"], "pallet");
    EXPECT_NEAR(pallet["slope_deg"].get<double>(), 21.29, 1e-9);
    EXPECT_EQ(pallet["size"].size(), 3u);
    EXPECT_DOUBLE_EQ(pallet["size"][0].get<double>(), 1.2);
    std::size_t pixels = 0;
    for (const auto& [name, count] : j["label_pixels"].items()) pixels += count.get<std::size_t>();
    EXPECT_EQ(pixels, 640u * 480u);
    EXPECT_GT(j["label_pixels"]["pallet"].get<std::size_t>(), 30000u);
}

}  // namespace
}  // namespace landsite
