#include "landsite/app/ViewStateJson.h"

#include <gtest/gtest.h>

namespace landsite::app {
namespace {

TEST(ViewStateJson, CarriesEveryFieldATestChecks) {
    ViewState v;
    v.mode = ViewMode::View3D;
    v.color = ColorMode::Kurtosis;
    v.sticky_selection = false;
    v.camera.yaw = 12.5f;
    v.camera.perspective = false;
    v.home.z = 6.0f;
    v.home.pivot_z = 5.0f;
    v.image = {4.0f, 0.25f, -0.5f};
    v.selection = {{2, 2}, {0, 3}};
    v.has_last_selected = true;
    v.last_selected = {2, 2};
    const nlohmann::json j = viewStateToJson(v);
    EXPECT_EQ(j["mode"], "3d");
    EXPECT_EQ(j["color"], "kurtosis");
    EXPECT_EQ(j["sticky_selection"], false);
    EXPECT_EQ(j["overlay3d"], true);
    EXPECT_FLOAT_EQ(j["camera"]["yaw"].get<float>(), 12.5f);
    EXPECT_EQ(j["camera"]["perspective"], false);
    EXPECT_FLOAT_EQ(j["home"]["z"].get<float>(), 6.0f);
    EXPECT_FLOAT_EQ(j["home"]["pivot"][2].get<float>(), 5.0f);
    EXPECT_FLOAT_EQ(j["image"]["zoom"].get<float>(), 4.0f);
    EXPECT_FLOAT_EQ(j["image"]["pan_x"].get<float>(), 0.25f);
    EXPECT_FLOAT_EQ(j["image"]["pan_y"].get<float>(), -0.5f);
    EXPECT_EQ(j["selection"], nlohmann::json::parse("[[0, 3], [2, 2]]"));
    EXPECT_EQ(j["last_selected"], nlohmann::json::parse("[2, 2]"));
    v.has_last_selected = false;
    EXPECT_TRUE(viewStateToJson(v)["last_selected"].is_null());
}

}  // namespace
}  // namespace landsite::app
