#include "web/render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace bcs::web {

namespace {
// Orthonormal frame (forward-zero direction, side, up) for each up axis.
void basis(UpAxis up, glm::vec3& e0, glm::vec3& e1, glm::vec3& e2) {
  if (up == UpAxis::z) { e0 = {1, 0, 0}; e1 = {0, 1, 0}; e2 = {0, 0, 1}; }
  else { e0 = {0, 0, 1}; e1 = {1, 0, 0}; e2 = {0, 1, 0}; }
}
}  // namespace

glm::vec3 up_vector(UpAxis up) { return up == UpAxis::z ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0); }

glm::vec3 camera_eye(const OrbitCamera& c) {
  glm::vec3 e0, e1, e2;
  basis(c.up, e0, e1, e2);
  const glm::vec3 dir = std::cos(c.pitch) * (std::cos(c.yaw) * e0 + std::sin(c.yaw) * e1) + std::sin(c.pitch) * e2;
  return c.target + c.distance * dir;
}

glm::mat4 camera_view(const OrbitCamera& c) { return glm::lookAt(camera_eye(c), c.target, up_vector(c.up)); }

glm::mat4 camera_projection(const OrbitCamera& c, float aspect, const BoundingSphere& scene) {
  const float d = glm::length(camera_eye(c) - scene.centre);
  const float r = scene.radius * 1.05f;
  const float near_plane = std::max(d - r, r * 1e-3f);
  const float far_plane = std::max(d + r, near_plane * 2.0f);
  return glm::perspective(c.fov_y, std::max(aspect, 1e-3f), near_plane, far_plane);
}

glm::mat4 picture_area_matrix(const PictureArea& area, glm::vec2 canvas) {
  // ndc' = scale * ndc + shift, with shift the area's centre in NDC; in clip space the shift
  // is multiplied by w (column 3), so clipping stays exact.
  const glm::vec2 shift(2.0f * area.centre.x / std::max(canvas.x, 1.0f) - 1.0f,
                        1.0f - 2.0f * area.centre.y / std::max(canvas.y, 1.0f));
  glm::mat4 m(1.0f);
  m[0][0] = m[1][1] = area.scale;
  m[3][0] = shift.x;
  m[3][1] = shift.y;
  return m;
}

OrbitCamera framed_camera(const BoundingSphere& scene, UpAxis up) {
  OrbitCamera c;
  c.up = up;
  c.target = scene.centre;
  c.distance = scene.radius / std::sin(0.5f * c.fov_y) * 1.08f;
  return c;
}

void orbit(OrbitCamera& c, float d_yaw, float d_pitch) {
  c.yaw = std::remainder(c.yaw + d_yaw, 2.0f * float(M_PI));
  c.pitch = std::clamp(c.pitch + d_pitch, -1.55f, 1.55f);
}

void pan(OrbitCamera& c, float dx, float dy, float viewport_height) {
  const glm::mat4 view = camera_view(c);
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
  const float world_per_px = 2.0f * c.distance * std::tan(0.5f * c.fov_y) / std::max(viewport_height, 1.0f);
  c.target += world_per_px * (-dx * right + dy * up);
}

void zoom(OrbitCamera& c, float factor) {
  if (factor > 0) c.distance = std::clamp(c.distance / factor, 1e-4f, 1e6f);
}

}  // namespace bcs::web
