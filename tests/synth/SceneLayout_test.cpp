#include "landsite/synth/SceneLayout.h"

#include <gtest/gtest.h>

#include "landsite/synth/SyntheticScene.h"

namespace landsite::synth {
namespace {

// What the sim rig relies on: the layout alone gives the objects a rendered scene reports.
TEST(SceneLayout, ObjectsAreTheRenderedScenesObjects) {
    for (const SynthSceneKind kind : {SynthSceneKind::Pallet, SynthSceneKind::Obstacles}) {
        SynthSpec spec;
        spec.scene = kind;
        spec.seed = 7;
        spec.width = 160;
        spec.height = 120;
        const SceneLayout layout = buildLayout(spec);
        const std::vector<SceneObject> rendered = makeScene(spec).truth.objects;
        ASSERT_EQ(layout.objects.size(), rendered.size());
        for (std::size_t k = 0; k < rendered.size(); ++k) {
            EXPECT_EQ(layout.objects[k].name, rendered[k].name);
            EXPECT_EQ(layout.objects[k].shape, rendered[k].shape);
            EXPECT_EQ(layout.objects[k].centre, rendered[k].centre);
            EXPECT_EQ(layout.objects[k].axes, rendered[k].axes);
            EXPECT_EQ(layout.objects[k].size, rendered[k].size);
        }
    }
}

TEST(SceneLayout, OneSolidPerObjectGroundFirst) {
    SynthSpec spec;
    spec.scene = SynthSceneKind::Obstacles;
    const SceneLayout layout = buildLayout(spec);
    ASSERT_FALSE(layout.objects.empty());
    EXPECT_EQ(layout.objects[0].label, SurfaceLabel::Ground);
    ASSERT_EQ(layout.solids.size(), layout.objects.size());
    for (std::size_t k = 0; k < layout.solids.size(); ++k) EXPECT_EQ(layout.solids[k].objectId(), static_cast<int>(k));
}

}  // namespace
}  // namespace landsite::synth
