#include "landsite/render/Camera.h"

#include <cmath>

#include <Eigen/Geometry>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

// The thesis's DrawScene stack written out with Eigen, independently of GLM.
Eigen::Vector3d thesisEye(const CameraPose& pose, const Eigen::Vector3d& p) {
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(radians(pose.pitch), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(radians(pose.yaw), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(radians(pose.roll), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const Eigen::Vector3d pivot(pose.pivot_x, pose.pivot_y, pose.pivot_z);
    const Eigen::Vector3d t(pose.x, pose.y, pose.z);
    const Eigen::Vector3d q = t + r * (p - pivot);
    return {q.x(), -q.y(), -q.z()};
}

glm::vec3 ndc(const glm::mat4& m, const glm::vec3& p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

TEST(Camera, ViewMatrixIsTheThesisStackAboutThePivot) {
    CameraPose pose;
    pose.x = 0.3f;
    pose.y = -0.2f;
    pose.z = 4.0f;
    pose.roll = 10.0f;
    pose.pitch = -25.0f;
    pose.yaw = 40.0f;
    pose.pivot_x = 0.5f;
    pose.pivot_y = 0.1f;
    pose.pivot_z = 3.0f;
    const glm::mat4 view = viewMatrix(pose);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3),
                                    Eigen::Vector3d(-0.7, 0.4, 5.5)}) {
        const glm::vec4 got = view * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
        const Eigen::Vector3d want = thesisEye(pose, p);
        EXPECT_NEAR(got.x, want.x(), 1e-5);
        EXPECT_NEAR(got.y, want.y(), 1e-5);
        EXPECT_NEAR(got.z, want.z(), 1e-5);
    }
}

TEST(Camera, ZeroPoseLooksDownTheOpticalAxis) {
    // Pose 0 (the thesis's key 0): the eye at the lens, the camera's +z straight ahead (-z in GL),
    // its +y (down in the image) down on the screen.
    const CameraPose pose;
    const glm::mat4 m = projectionMatrix(pose, 1.0f) * viewMatrix(pose);
    const glm::vec3 ahead = ndc(m, {0, 0, 3});
    EXPECT_NEAR(ahead.x, 0, 1e-6);
    EXPECT_NEAR(ahead.y, 0, 1e-6);
    EXPECT_LT(ahead.z, 1.0f);
    EXPECT_LT(ndc(m, {0, 0.5f, 3}).y, 0.0f);  // image-down is screen-down
    EXPECT_GT(ndc(m, {0.5f, 0, 3}).x, 0.0f);  // image-right is screen-right
}

TEST(Camera, OrthographicMatchesPerspectiveAtThePivotsDepth) {
    CameraPose pose;
    pose.z = 6.0f;
    pose.pivot_z = 6.0f;
    const float aspect = 1.5f;
    const glm::mat4 view = viewMatrix(pose);
    const glm::vec3 edge(1.2f, 0.8f, 6.0f);  // a point in the pivot's plane
    const glm::vec3 persp = ndc(projectionMatrix(pose, aspect) * view, edge);
    pose.perspective = false;
    const glm::vec3 ortho = ndc(projectionMatrix(pose, aspect) * view, edge);
    EXPECT_NEAR(persp.x, ortho.x, 1e-4);
    EXPECT_NEAR(persp.y, ortho.y, 1e-4);
    // And the orthographic view does not shrink with depth.
    const glm::vec3 far = ndc(projectionMatrix(pose, aspect) * view, {1.2f, 0.8f, 12.0f});
    EXPECT_NEAR(far.x, ortho.x, 1e-4);
}

TEST(Camera, FitFramesTheWholeCloudTightly) {
    Scene scene;
    for (int k = 0; k < 200; ++k) {
        Point p;
        p.x = -1.5f + 3.0f * (k % 20) / 19.0f;
        p.y = -0.5f + 1.0f * (k / 20) / 9.0f;
        p.z = 4.0f + 0.3f * std::sin(k * 0.7f);
        scene.points.push_back(p);
    }
    const float aspect = 4.0f / 3.0f;
    const CameraPose pose = fitCameraToScene(scene, aspect);
    EXPECT_NEAR(pose.pivot_x, 0.0f, 1e-5);
    EXPECT_NEAR(pose.pivot_y, 0.0f, 1e-5);
    EXPECT_EQ(pose.roll, 0.0f);
    EXPECT_EQ(pose.pitch, 0.0f);
    EXPECT_EQ(pose.yaw, 0.0f);
    const glm::mat4 m = projectionMatrix(pose, aspect) * viewMatrix(pose);
    float widest = 0;
    for (const Point& p : scene.points) {
        const glm::vec3 q = ndc(m, {p.x, p.y, p.z});
        EXPECT_LE(std::fabs(q.x), 1.0f);
        EXPECT_LE(std::fabs(q.y), 1.0f);
        EXPECT_GT(q.z, -1.0f);
        EXPECT_LT(q.z, 1.0f);
        widest = std::max({widest, std::fabs(q.x), std::fabs(q.y)});
    }
    EXPECT_GT(widest, 0.8f) << "the cloud fills little of the view";
}

TEST(Camera, FitIgnoresNonFinitePointsAndHandlesAnEmptyScene) {
    Scene empty;
    EXPECT_FLOAT_EQ(fitCameraToScene(empty).z, 5.0f);
    Scene scene;
    Point a, b, bad;
    a.z = 2.0f;
    b.x = 1.0f;
    b.z = 2.0f;
    bad.x = std::nanf("");
    scene.points = {a, b, bad};
    const CameraPose pose = fitCameraToScene(scene);
    EXPECT_NEAR(pose.pivot_x, 0.5f, 1e-6);
    EXPECT_TRUE(std::isfinite(pose.z));
    EXPECT_GT(pose.z, 0.0f);
}

}  // namespace
}  // namespace landsite
