#include "landsite/analysis/AnalysisOptions.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

TEST(AnalysisOptions, DefaultsPassAndUpIsNormalised) {
    AnalysisOptions o;
    o.up = Eigen::Vector3d(0, -3, 4);
    EXPECT_NO_THROW(o.check());
    EXPECT_NEAR(o.up.norm(), 1.0, 1e-15);
    EXPECT_NEAR(o.up.y(), -0.6, 1e-15);
    EXPECT_NEAR(o.up.z(), 0.8, 1e-15);
}

TEST(AnalysisOptions, GridLimitsAreInclusive) {
    AnalysisOptions o;
    o.rows = 1;
    o.cols = 1000;
    EXPECT_NO_THROW(o.check());
}

// The sliders' spans (the viewer's) lie inside what check() allows, end to end; the grid's and the
// angles' ends are check()'s own, so one past them is refused.
TEST(AnalysisOptions, EverySpanEndPassesTheCheck) {
    const std::vector<std::pair<std::function<void(AnalysisOptions&, double)>, OptionSpan>> spans = {
        {[](AnalysisOptions& o, double v) { o.rows = o.cols = static_cast<int>(v); }, kGridSideSpan},
        {[](AnalysisOptions& o, double v) { o.max_slope_deg = v; }, kMaxSlopeSpan},
        {[](AnalysisOptions& o, double v) { o.max_neighbor_deg = v; }, kMaxNeighborSpan},
        {[](AnalysisOptions& o, double v) { o.max_residual_m = v; }, kMaxResidualSpan},
        {[](AnalysisOptions& o, double v) { o.min_points = static_cast<int>(v); }, kMinPointsSpan},
        {[](AnalysisOptions& o, double v) { o.slope_confidence = v; }, kSlopeConfidenceSpan},
    };
    for (const auto& [set, span] : spans) {
        for (const double v : {span.lo, span.hi}) {
            AnalysisOptions o;
            set(o, v);
            EXPECT_NO_THROW(o.check()) << v;
        }
    }
    for (const auto& [set, beyond] : std::vector<std::pair<std::function<void(AnalysisOptions&)>, const char*>>{
             {[](AnalysisOptions& o) { o.rows = static_cast<int>(kGridSideSpan.hi) + 1; }, "grid"},
             {[](AnalysisOptions& o) { o.max_slope_deg = kMaxSlopeSpan.hi + 0.01; }, "slope"},
             {[](AnalysisOptions& o) { o.max_neighbor_deg = kMaxNeighborSpan.hi + 0.01; }, "neighbour"},
             {[](AnalysisOptions& o) { o.min_points = static_cast<int>(kMinPointsSpan.lo) - 1; }, "points"}}) {
        AnalysisOptions o;
        set(o);
        EXPECT_THROW(o.check(), OptionsError) << beyond;
    }
}

struct BadOption {
    const char* what;
    std::function<void(AnalysisOptions&)> spoil;
    const char* flag;
};

class AnalysisOptionsRejects : public ::testing::TestWithParam<BadOption> {};

TEST_P(AnalysisOptionsRejects, NamingTheFlag) {
    AnalysisOptions o;
    GetParam().spoil(o);
    try {
        o.check();
        FAIL() << GetParam().what << " was accepted";
    } catch (const OptionsError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().flag), std::string::npos) << e.what();
    }
}

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    EachLimit, AnalysisOptionsRejects,
    ::testing::Values(BadOption{"rows 0", [](AnalysisOptions& o) { o.rows = 0; }, "--grid"},
                      BadOption{"cols 1001", [](AnalysisOptions& o) { o.cols = 1001; }, "--grid"},
                      BadOption{"rows -3", [](AnalysisOptions& o) { o.rows = -3; }, "--grid"},
                      BadOption{"slope 0", [](AnalysisOptions& o) { o.max_slope_deg = 0; }, "--max-slope"},
                      BadOption{"slope 91", [](AnalysisOptions& o) { o.max_slope_deg = 91; }, "--max-slope"},
                      BadOption{"slope NaN", [](AnalysisOptions& o) { o.max_slope_deg = kNan; }, "--max-slope"},
                      BadOption{"neighbour -1", [](AnalysisOptions& o) { o.max_neighbor_deg = -1; },
                                "--max-neighbor"},
                      BadOption{"neighbour 200", [](AnalysisOptions& o) { o.max_neighbor_deg = 200; },
                                "--max-neighbor"},
                      BadOption{"residual 0", [](AnalysisOptions& o) { o.max_residual_m = 0; }, "--max-residual"},
                      BadOption{"residual inf", [](AnalysisOptions& o) { o.max_residual_m = kInf; },
                                "--max-residual"},
                      BadOption{"min points 3", [](AnalysisOptions& o) { o.min_points = 3; }, "--min-points"},
                      BadOption{"up zero", [](AnalysisOptions& o) { o.up.setZero(); }, "--up"},
                      BadOption{"up NaN", [](AnalysisOptions& o) { o.up.x() = kNan; }, "--up"},
                      BadOption{"confidence -0.5", [](AnalysisOptions& o) { o.slope_confidence = -0.5; },
                                "--slope-confidence"},
                      BadOption{"confidence NaN", [](AnalysisOptions& o) { o.slope_confidence = kNan; },
                                "--slope-confidence"},
                      BadOption{"threads -1", [](AnalysisOptions& o) { o.threads = -1; }, "--threads"},
                      BadOption{"sites -1", [](AnalysisOptions& o) { o.max_sites = -1; }, "--max-sites"},
                      BadOption{"step 0", [](AnalysisOptions& o) { o.max_step_m = 0; }, "--max-step"},
                      BadOption{"kurtosis inf", [](AnalysisOptions& o) { o.max_kurtosis = kInf; }, "--max-kurtosis"},
                      BadOption{"radius 0", [](AnalysisOptions& o) { o.vehicle_radius_m = 0; }, "--vehicle-radius"},
                      BadOption{"margin -1", [](AnalysisOptions& o) { o.margin_m = -1; }, "--margin"},
                      BadOption{"margin NaN", [](AnalysisOptions& o) { o.margin_m = kNan; }, "--margin"},
                      BadOption{"obstacle 0", [](AnalysisOptions& o) { o.max_obstacle_m = 0; }, "--max-obstacle"}));

TEST(Criteria, NamesRoundTripAndUnknownNamesTheFlag) {
    for (Criteria c : {Criteria::Landsite, Criteria::Thesis}) EXPECT_EQ(parseCriteria(toString(c)), c);
    EXPECT_THROW(parseCriteria("nasa"), OptionsError);
    AnalysisOptions o;
    EXPECT_TRUE(std::isnan(o.max_kurtosis));  // the kurtosis test is off unless asked for
    o.max_kurtosis = 3.0;
    EXPECT_NO_THROW(o.check());
}

TEST(FitMethod, NamesRoundTrip) {
    for (FitMethod m : {FitMethod::Tls, FitMethod::Ols, FitMethod::Disparity})
        EXPECT_EQ(parseFitMethod(toString(m)), m);
    EXPECT_STREQ(toString(FitMethod::Disparity), "disparity");
}

TEST(FitMethod, UnknownNameNamesTheFlag) {
    try {
        parseFitMethod("TLS!");
        FAIL();
    } catch (const OptionsError& e) {
        EXPECT_NE(std::string(e.what()).find("--fit"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("TLS!"), std::string::npos);
    }
}

}  // namespace
}  // namespace landsite
