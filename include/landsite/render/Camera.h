#pragma once
// The 3D view's matrices from a CameraPose (see ViewState.h for the convention), and the home pose
// that frames a cloud. GLM, column vectors, OpenGL clip space.
#include <glm/mat4x4.hpp>

#include "landsite/core/Scene.h"
#include "landsite/render/ViewState.h"

namespace landsite {

// Clip planes of both projections, metres from the eye. The 24-bit depth buffer resolves about
// z^2 / (near * 2^24): 0.15 mm at 5 m, ample for planes a centimetre apart.
inline constexpr float kNearPlane = 0.01f;
inline constexpr float kFarPlane = 1000.0f;

// World (camera frame of the scene) to eye: the thesis's glScalef(1,-1,-1), glTranslatef,
// glRotatef(pitch, x), glRotatef(yaw, y), glRotatef(roll, z), about the pivot.
glm::mat4 viewMatrix(const CameraPose& pose);

// Perspective (gluPerspective with pose.fov_deg) or orthographic with the same extent at the
// pivot's depth, so that toggling the projection keeps the scene's size. aspect = width / height.
glm::mat4 projectionMatrix(const CameraPose& pose, float aspect);

// The home pose: the pivot at the centre of the cloud's bounding box, looking along the camera's
// optical axis (no rotation) from far enough that the whole box fits the view at `aspect`.
// An empty scene gives a pose 5 m in front of the origin.
CameraPose fitCameraToScene(const Scene& scene, float aspect = 4.0f / 3.0f, float fov_deg = 45.0f);

}  // namespace landsite
