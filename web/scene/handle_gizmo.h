#pragma once
// The on-screen gizmo of the active deformation handle (no GL): with the "select handles"
// tool and at least one handle, three arrows from the handle's centroid as drawn, along the
// world's x, y and z, and three rings round them. Pressing an arrow and dragging translates
// the handle along that axis by the pointer's motion projected onto the arrow on screen;
// pressing a ring and dragging turns it about that axis so that the ring's point under the
// pointer follows the pointer round the centre (PartDrag, kind handle).
#include <array>
#include <functional>
#include <optional>

#include <glm/glm.hpp>

namespace bcs::web {

class SceneView;

struct HandleGizmo {
  int handle = -1;
  glm::vec3 centre{0.0f};  // world
  float length = 1;        // of each arrow, world units
  glm::vec3 tip(int axis) const {
    glm::vec3 t = centre;
    t[axis] += length;
    return t;
  }
  float ring_radius() const { return 0.75f * length; }
  // The point at `angle` (radians) of the ring round `axis`, which turns positively (right
  // hand) about the axis as the angle grows: from the next axis towards the one after it.
  glm::vec3 ring_point(int axis, float angle) const;
};

// The gizmo shown, or nullopt (another tool, no handle).
std::optional<HandleGizmo> handle_gizmo(const SceneView& view);

using ScreenProjection = std::function<glm::vec3(const glm::vec3& world)>;  // App::project
// The arrow (0 x, 1 y, 2 z) whose outer three quarters pass within `slop` CSS pixels of `at`
// (the nearest), or -1.
int gizmo_axis_at(const HandleGizmo& g, const ScreenProjection& project, glm::vec2 at, float slop = 8);
// World units along `axis` for the pointer moved from `from` to `to`: the motion's component
// along the arrow's screen direction, scaled by the arrow's length on screen.
float gizmo_offset(const HandleGizmo& g, const ScreenProjection& project, int axis, glm::vec2 from, glm::vec2 to);
// The ring (about 0 x, 1 y, 2 z) that passes within `slop` CSS pixels of `at` (the nearest), or -1.
int gizmo_ring_at(const HandleGizmo& g, const ScreenProjection& project, glm::vec2 at, float slop = 6);
// The angle (radians, in [0, 2 pi)) of the point of ring `axis` seen in the direction of `at`
// from the gizmo's centre on screen, or nullopt when the ring is seen edge-on.
std::optional<float> gizmo_ring_angle(const HandleGizmo& g, const ScreenProjection& project, int axis, glm::vec2 at);

}  // namespace bcs::web
