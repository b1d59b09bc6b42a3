#include "landsite/app/ViewerOptions.h"

#include <fstream>

#include <gtest/gtest.h>

#include "TestScene.h"
#include "landsite/core/Error.h"

namespace landsite::app {
namespace {

TEST(ViewerOptions, TheDefaultsPass) {
    ViewerOptions o;
    EXPECT_NO_THROW(o.check());
}

TEST(ViewerOptions, EachBadValueIsNamed) {
    test::TempFolder folder;
    const auto fails_with = [](const ViewerOptions& o, const std::string& needle) {
        try {
            o.check();
        } catch (const Error& e) {
            return std::string(e.what()).find(needle) != std::string::npos;
        }
        return false;
    };
    ViewerOptions small;
    small.width = 100;
    EXPECT_TRUE(fails_with(small, "--size"));
    ViewerOptions missing;
    missing.scene = folder / "nope.ppm";
    EXPECT_TRUE(fails_with(missing, "nope.ppm"));
    ViewerOptions no_dir;
    no_dir.output_dir = folder / "none";
    EXPECT_TRUE(fails_with(no_dir, "--output-dir"));
    ViewerOptions budget;
    budget.max_points = -5;
    EXPECT_TRUE(fails_with(budget, "--max-points"));
    budget.max_points = 0;  // every point
    EXPECT_NO_THROW(budget.check());
    ViewerOptions frames;
    frames.exit_after_frames = -1;
    EXPECT_TRUE(fails_with(frames, "--exit-after-frames"));
    ViewerOptions report;
    report.report_state = folder / "state.json";
    std::ofstream(report.report_state) << "{}";
    EXPECT_TRUE(fails_with(report, "--report-state"));  // never overwritten
    ViewerOptions limits;
    limits.analysis.max_slope_deg = 95;
    EXPECT_TRUE(fails_with(limits, "--max-slope"));
}

}  // namespace
}  // namespace landsite::app
