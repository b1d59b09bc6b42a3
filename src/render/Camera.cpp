#include "landsite/render/Camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace landsite {

glm::mat4 viewMatrix(const CameraPose& pose) {
    glm::mat4 m = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, -1.0f));
    m = glm::translate(m, glm::vec3(pose.x, pose.y, pose.z));
    m = glm::rotate(m, glm::radians(pose.pitch), glm::vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(pose.yaw), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(pose.roll), glm::vec3(0, 0, 1));
    return glm::translate(m, glm::vec3(-pose.pivot_x, -pose.pivot_y, -pose.pivot_z));
}

glm::mat4 projectionMatrix(const CameraPose& pose, float aspect) {
    if (!(aspect > 0.0f)) aspect = 1.0f;
    const float fov = glm::radians(std::clamp(pose.fov_deg, 1.0f, 170.0f));
    if (pose.perspective) return glm::perspective(fov, aspect, kNearPlane, kFarPlane);
    // The pivot sits pose.z in front of the eye whatever the angles (they turn about it), so
    // this extent keeps the pivot's neighbourhood the size the perspective view gives it.
    const float half_h = std::max(pose.z, 0.05f) * std::tan(fov / 2.0f);
    const float half_w = half_h * aspect;
    return glm::ortho(-half_w, half_w, -half_h, half_h, -kFarPlane, kFarPlane);
}

CameraPose fitCameraToScene(const Scene& scene, float aspect, float fov_deg) {
    CameraPose pose;
    pose.fov_deg = fov_deg;
    constexpr float inf = std::numeric_limits<float>::infinity();
    glm::vec3 lo(inf), hi(-inf);
    for (const Point& p : scene.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        lo = glm::min(lo, glm::vec3(p.x, p.y, p.z));
        hi = glm::max(hi, glm::vec3(p.x, p.y, p.z));
    }
    if (!(lo.x <= hi.x)) {
        pose.z = 5.0f;
        return pose;
    }
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const glm::vec3 half = glm::max((hi - lo) * 0.5f, glm::vec3(1e-3f));
    pose.pivot_x = centre.x;
    pose.pivot_y = centre.y;
    pose.pivot_z = centre.z;
    // Looking along +z of the camera frame: the box's near face must fit both half-angles.
    if (!(aspect > 0.0f)) aspect = 1.0f;
    const float tan_v = std::tan(glm::radians(std::clamp(fov_deg, 1.0f, 170.0f)) / 2.0f);
    const float tan_h = tan_v * aspect;
    const float margin = 1.08f;
    pose.z = half.z + margin * std::max(half.y / tan_v, half.x / tan_h);
    return pose;
}

}  // namespace landsite
