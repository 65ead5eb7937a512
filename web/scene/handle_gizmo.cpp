#include "web/scene/handle_gizmo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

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

glm::vec3 HandleGizmo::ring_point(int axis, float angle) const {
  glm::vec3 p = centre;
  p[(axis + 1) % 3] += ring_radius() * std::cos(angle);
  p[(axis + 2) % 3] += ring_radius() * std::sin(angle);
  return p;
}

namespace {
constexpr int kRingSamples = 96;
constexpr float kTwoPi = 2 * std::numbers::pi_v<float>;
float ring_angle(int i) { return kTwoPi * static_cast<float>(i) / kRingSamples; }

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

int gizmo_ring_at(const HandleGizmo& g, const ScreenProjection& project, glm::vec2 at, float slop) {
  int best = -1;
  float best_d = slop;
  for (int a = 0; a < 3; ++a) {
    glm::vec3 prev = project(g.ring_point(a, 0));
    for (int i = 1; i <= kRingSamples; ++i) {
      const glm::vec3 p = project(g.ring_point(a, ring_angle(i)));
      if (p.z <= 1 && prev.z <= 1)
        if (const float d = segment_distance(at, xy(prev), xy(p)); d <= best_d) best = a, best_d = d;
      prev = p;
    }
  }
  return best;
}

std::optional<float> gizmo_ring_angle(const HandleGizmo& g, const ScreenProjection& project, int axis, glm::vec2 at) {
  const glm::vec2 c = xy(project(g.centre));
  const glm::vec2 d = at - c;
  if (glm::dot(d, d) < 1e-6f) return std::nullopt;
  std::array<glm::vec2, kRingSamples + 1> q;  // the ring on screen, from the centre
  float area = 0, reach = 0;
  for (int i = 0; i <= kRingSamples; ++i) {
    q[i] = xy(project(g.ring_point(axis, ring_angle(i)))) - c;
    reach = std::max(reach, glm::length(q[i]));
    if (i > 0) area += 0.5f * (q[i - 1].x * q[i].y - q[i - 1].y * q[i].x);
  }
  // Seen nearly edge-on the ring is a flat ellipse, and which of its points the pointer means
  // is not well defined: no turn then (the other rings, or the sliders, do it).
  if (std::abs(area) < 0.15f * std::numbers::pi_v<float> * reach * reach) return std::nullopt;
  // The pointer's direction lies between two neighbouring samples' directions; interpolate
  // the ring's angle between them.
  const float want = std::atan2(d.y, d.x);
  const auto wrap = [](float x) { return std::remainder(x, kTwoPi); };  // to [-pi, pi]
  for (int i = 1; i <= kRingSamples; ++i) {
    const float from = std::atan2(q[i - 1].y, q[i - 1].x);
    const float step = wrap(std::atan2(q[i].y, q[i].x) - from), part = wrap(want - from);
    if (std::abs(step) > 1e-7f && part / step >= 0 && part / step <= 1)
      return std::fmod(ring_angle(i - 1) + part / step * (kTwoPi / kRingSamples) + kTwoPi, kTwoPi);
  }
  return std::nullopt;
}

}  // namespace bcs::web
