#include "landsite/capture/FrameSources.h"

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

TEST(FrameSources, SourceSpellings) {
    EXPECT_EQ(parseSourceSpec("sim").kind, SourceKind::Sim);
    EXPECT_EQ(parseSourceSpec("usb").kind, SourceKind::Usb);
    EXPECT_EQ(parseSourceSpec("usb:1e10:2002").argument, "1e10:2002");
    const SourceSpec v = parseSourceSpec("v4l2:/dev/video2");
    EXPECT_EQ(v.kind, SourceKind::V4l2);
    EXPECT_EQ(v.argument, "/dev/video2");
    EXPECT_EQ(parseSourceSpec("v4l2").argument, "/dev/video0");
    const SourceSpec r = parseSourceSpec("replay:some/dir:with:colons");
    EXPECT_EQ(r.kind, SourceKind::Replay);
    EXPECT_EQ(r.argument, "some/dir:with:colons");
    EXPECT_THROW(parseSourceSpec("replay"), OptionsError);
    EXPECT_THROW(parseSourceSpec("usb:nothex"), OptionsError);
    EXPECT_THROW(parseSourceSpec("camera"), OptionsError);
    EXPECT_THROW(parseSourceSpec("sim:fast"), OptionsError);
}

TEST(FrameSources, OpensTheSimRig) {
    FrameSourceOptions o;
    o.sim.width = 160;
    o.sim.height = 120;
    o.sim.supersample = 1;
    auto source = openFrameSource(parseSourceSpec("sim"), o);
    EXPECT_NE(source->describe().find("sim rig 160x120"), std::string::npos) << source->describe();
    ASSERT_TRUE(source->calibration().has_value());
    auto frame = source->next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->left.size(), cv::Size(160, 120));
}

}  // namespace
}  // namespace landsite
