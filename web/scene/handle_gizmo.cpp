#include "web/scene/handle_gizmo.h"

#include <algorithm>

#include "web/render/bounding_sphere.h"
#include "web/scene/scene_view.h"

namespace bcs::web {

std::optional<HandleGizmo> handle_gizmo(const SceneView& sv) {
  const std::vector<std::vector<int>>& handles = sv.scene().params().deformation.handles;
  if (sv.tool() != SceneTool::select_handles || handles.empty()) return std::nullopt;
  HandleGizmo g;
  g.handle = std::clamp(sv.selection().active_handle, 0, static_cast<int>(handles.size()) - 1);
  const std::vector<int>& faces = handles[g.handle];
  if (faces.empty()) return std::nullopt;
  for (int f : faces) g.centre += sv.cover_face_world(f);
  g.centre /= static_cast<float>(faces.size());
  g.length = 0.35f * bounding_sphere(sv.scene().cover_base()).radius;
  return g;
}

namespace {
float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float t = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f) : 0.0f;
  return glm::length(a + t * ab - p);
}
glm::vec2 xy(const glm::vec3& v) { return {v.x, v.y}; }
}  // namespace

int gizmo_axis_at(const HandleGizmo& g, const ScreenProjection& project, glm::vec2 at, float slop) {
  const glm::vec2 c = xy(project(g.centre));
  int best = -1;
  float best_d = slop;
  for (int a = 0; a < 3; ++a) {
    const glm::vec3 tip = project(g.tip(a));
    if (tip.z > 1) continue;
    // The inner quarter is left out: there the three arrows meet and none is meant.
    const float d = segment_distance(at, c + 0.25f * (xy(tip) - c), xy(tip));
    if (d <= best_d) best = a, best_d = d;
  }
  return best;
}

float gizmo_offset(const HandleGizmo& g, const ScreenProjection& project, int axis, glm::vec2 from, glm::vec2 to) {
  const glm::vec2 s = xy(project(g.tip(axis))) - xy(project(g.centre));  // the arrow on screen
  const float len2 = glm::dot(s, s);
  if (len2 < 1e-6f) return 0;  // seen end-on: no direction to follow
  return glm::dot(to - from, s) / len2 * g.length;
}

}  // namespace bcs::web
