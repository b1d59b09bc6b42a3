#include "landsite/app/ViewStateJson.h"

namespace landsite::app {

nlohmann::json cameraPoseToJson(const CameraPose& pose) {
    return {{"x", pose.x},
            {"y", pose.y},
            {"z", pose.z},
            {"roll", pose.roll},
            {"pitch", pose.pitch},
            {"yaw", pose.yaw},
            {"perspective", pose.perspective},
            {"fov_deg", pose.fov_deg},
            {"pivot", {pose.pivot_x, pose.pivot_y, pose.pivot_z}}};
}

nlohmann::json imageViewToJson(const ImageView& image) {
    return {{"zoom", image.zoom}, {"pan_x", image.pan_x}, {"pan_y", image.pan_y}};
}

nlohmann::json viewStateToJson(const ViewState& view) {
    nlohmann::json selection = nlohmann::json::array();
    for (const auto& [row, col] : view.selection) selection.push_back({row, col});
    return {{"mode", toString(view.mode)},
            {"color", toString(view.color)},
            {"overlay3d", view.overlay3d},
            {"show_planes", view.show_planes},
            {"sticky_selection", view.sticky_selection},
            {"show_help", view.show_help},
            {"point_size", view.point_size},
            {"tint_opacity", view.tint_opacity},
            {"show_color_bar", view.show_color_bar},
            {"camera", cameraPoseToJson(view.camera)},
            {"home", cameraPoseToJson(view.home)},
            {"image", imageViewToJson(view.image)},
            {"selection", selection},
            {"last_selected", view.has_last_selected
                                  ? nlohmann::json{view.last_selected.first, view.last_selected.second}
                                  : nlohmann::json(nullptr)}};
}

}  // namespace landsite::app
