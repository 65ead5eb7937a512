#pragma once
// Orbit camera: looks at `target` from `distance`, at azimuth `yaw` about the up axis and
// elevation `pitch` above the plane perpendicular to it (radians). Pure math, no GL: input
// handling (web/platform/input_router.h) and the bridge (setCamera) edit these fields directly.
#include <glm/glm.hpp>

#include "web/render/bounding_sphere.h"

namespace bcs::web {

enum class UpAxis { z, y };

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float distance = 4.0f;
  float yaw = 0.6f;
  float pitch = 0.78f;   // 45 degrees: the torus's hole is seen through at the centre
  float fov_y = 0.70f;   // 40 degrees
  UpAxis up = UpAxis::z;
};

glm::vec3 up_vector(UpAxis up);
glm::vec3 camera_eye(const OrbitCamera& c);
glm::mat4 camera_view(const OrbitCamera& c);
// Near and far planes enclose `scene` with margin, wherever the camera is.
glm::mat4 camera_projection(const OrbitCamera& c, float aspect, const BoundingSphere& scene);

// Where the picture goes in the canvas: the full-canvas picture scaled by `scale` (<= 1)
// about the canvas's centre, which lands at `centre` (CSS pixels, y down). The app puts it
// in the part of the canvas no panel covers (web/ui/view_area.h).
struct PictureArea {
  glm::vec2 centre{0.0f};
  float scale = 1.0f;
};
// The clip-space matrix that does it, applied after the projection (depth unchanged).
glm::mat4 picture_area_matrix(const PictureArea& area, glm::vec2 canvas_css);

// The default view of `scene`: whole sphere visible with a margin, 45 degrees above.
OrbitCamera framed_camera(const BoundingSphere& scene, UpAxis up);

void orbit(OrbitCamera& c, float d_yaw, float d_pitch);  // pitch clamped short of the poles
// Moves the target so the scene follows the pointer: (dx, dy) in CSS pixels of a viewport
// `viewport_height` CSS pixels tall.
void pan(OrbitCamera& c, float dx, float dy, float viewport_height);
void zoom(OrbitCamera& c, float factor);  // distance /= factor, clamped to a sane range

}  // namespace bcs::web
