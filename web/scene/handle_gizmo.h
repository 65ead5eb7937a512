#pragma once
// The on-screen gizmo of the active deformation handle (no GL): with the "select handles"
// tool and at least one handle, three arrows from the handle's centroid as drawn, along the
// world's x, y and z; pressing an arrow and dragging translates the handle along that axis
// by the pointer's motion projected onto the arrow on screen (PartDrag, kind handle).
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

}  // namespace bcs::web
