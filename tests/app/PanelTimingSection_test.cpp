// The Timing section's lines: before anything is open, and once a scene is read and analysed.
#include "PanelTimingSection.h"

#include <gtest/gtest.h>

#include "TestScene.h"
#include "landsite/io/DataSet.h"

namespace landsite::app {
namespace {

TEST(PanelTimingSection, WithNothingOpenItShowsReadAnalysisAndFrame) {
    test::TempFolder out;
    ViewerSession session(AnalysisOptions{}, out.path());
    const std::vector<std::string> expected = {
        "Read            0.0 ms",
        "Analysis        0.0 ms",
        "Frame work    12.50 ms  (CPU)",
        "Frame         20.00 ms  (50 fps)",
    };
    // The work and the interval are apart (the swap, a wait for the display); ms and fps agree.
    EXPECT_EQ(timingLines(session, FrameStats{12.5, 50.0}), expected);
}

TEST(PanelTimingSection, AnOpenSceneAddsItsSizeFirst) {
    test::TempFolder folder;
    writeDataSet(test::makeRampScene(), folder / "ramp.ppm");
    AnalysisOptions options;
    options.rows = options.cols = 5;
    options.threads = 1;
    ViewerSession session(options, folder.path());
    session.open(folder / "ramp.ppm");
    for (int k = 0; k < 3; ++k) {  // a load may queue an analysis when it is taken
        session.waitIdle();
        session.poll();
    }
    ASSERT_NE(session.scene(), nullptr);
    const std::vector<std::string> lines = timingLines(session, FrameStats{});
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], std::to_string(session.scene()->points.size()) + " points, 200 x 150 image");
    EXPECT_EQ(lines[1].rfind("Read ", 0), 0u);
    EXPECT_EQ(lines[3], "Frame work     0.00 ms  (CPU)");
    EXPECT_EQ(lines[4], "Frame           -     (no frame yet)");
    EXPECT_EQ(session.capturedFrames(), 0) << "no captured frame, so no capture lines";
}

}  // namespace
}  // namespace landsite::app
