#include "web/platform/cover_pointer.h"

#include <imgui.h>

#include <cmath>
#include <numbers>

#include "core/realize/tube_path.h"
#include "web/scene/handle_gizmo.h"

namespace bcs::web {

namespace {
constexpr float kClickSlop = 3;        // CSS pixels a click may move
constexpr float kLassoDepth = 0.02f;   // where a lasso is drawn: just behind the near plane
struct Press {
  glm::vec2 at{0.0f};
  float depth = 0;  // of the plane a dragged part moves in
  bool moved = false;
  HandleGizmo gizmo;  // a handle's arrow or ring dragged: the gizmo as pressed, and which
  int axis = -1;
  int ring = -1;
  float ring_angle = 0;  // the ring's angle under the pointer last seen (radians)
  double turned = 0;     // the turn so far (radians), which may pass a whole turn
};
Press g_press;

ScreenProjection projection(App& app) {
  return [&app](const glm::vec3& w) { return app.project(w); };
}

bool begin_press(App& app, SceneView& sv, float x, float y) {
  const SceneTool tool = sv.tool();
  g_press = Press{};
  g_press.at = {x, y};
  if (tool == SceneTool::select_handles) {
    if (const auto g = handle_gizmo(sv))  // an arrow of the gizmo: move the handle along it
      if (const int axis = gizmo_axis_at(*g, projection(app), {x, y}); axis >= 0) {
        g_press.gizmo = *g, g_press.axis = axis;
        sv.part_drag().begin_handle(sv.scene(), g->handle);
        return true;
      }
    if (const auto g = handle_gizmo(sv))  // a ring: turn the handle about its axis
      if (const int ring = gizmo_ring_at(*g, projection(app), {x, y}); ring >= 0)
        if (const auto angle = gizmo_ring_angle(*g, projection(app), ring, {x, y})) {
          g_press.gizmo = *g, g_press.ring = ring, g_press.ring_angle = *angle;
          sv.part_drag().begin_handle(sv.scene(), g->handle);
          return true;
        }
    // Anywhere else off the panels: a click or a lasso.
    sv.stroke().begin(StrokeKind::lasso, {x, y}, app.unproject(x, y, kLassoDepth));
    return true;
  }
  const std::optional<PickResult> hit = app.surface_hit(x, y);
  if (!hit || hit->hit.layer < 1) return false;
  const std::optional<CoverPart> part = sv.part_at(hit->hit.layer, hit->hit.face);
  if (!part) return false;
  const bool can_move = tool == SceneTool::fibers || tool == SceneTool::move_layers;
  if (part->part == RealizedPart::station && can_move) {
    g_press.depth = app.project(*sv.station_world(part->component)).z;
    sv.part_drag().begin_station(sv.scene(), part->component);
    return true;
  }
  if (part->part == RealizedPart::layer && tool == SceneTool::move_layers) {
    g_press.depth = app.project(hit->point).z;
    sv.part_drag().begin_layer(sv.scene(), part->layer);
    return true;
  }
  if (part->part == RealizedPart::tube && tool == SceneTool::reroute_tube) {
    CoverStroke& s = sv.stroke();
    s.begin(StrokeKind::tube, {x, y}, hit->point);
    s.component = part->component, s.layer = part->layer, s.through = hit->point;
    return true;
  }
  return false;
}

void end_stroke(App& app, SceneView& sv, bool released, float x, float y) {
  CoverStroke s = sv.stroke();
  sv.stroke().clear();
  if (!released) return;
  if (s.kind == StrokeKind::lasso && !g_press.moved) {  // a click: toggle the face under it
    if (const auto hit = app.surface_hit(x, y))
      if (const auto part = sv.part_at(hit->hit.layer, hit->hit.face)) sv.selection().toggle(part->cover_face);
  } else if (s.kind == StrokeKind::lasso && s.points.size() >= 3) {
    sv.selection().add(faces_in_lasso(app, s.points));
  } else if (s.kind == StrokeKind::tube && g_press.moved && s.points.size() >= 2) {
    const std::vector<Vec3> stroke = stroke_points(app, s.points, s.through);
    if (sv.jobs().run([&](Scene& scene) { scene.reroute_tube(s.component, s.layer, stroke); })) sv.sync_gpu();
  }
}
}  // namespace

std::vector<int> faces_in_lasso(App& app, const std::vector<glm::vec2>& polygon) {
  SceneView& sv = app.scene();
  std::vector<int> out;
  const int faces = sv.scene().realization().cover->cover.mesh.num_faces();
  for (int cf = 0; cf < faces; ++cf) {
    const glm::vec3 p = app.project(sv.cover_face_world(cf));
    if (p.z <= 1 && inside_polygon(polygon, {p.x, p.y})) out.push_back(cf);
  }
  return out;
}

std::vector<Vec3> stroke_points(App& app, const std::vector<glm::vec2>& screen, const glm::vec3& through) {
  const glm::mat4 model = app.scene().realization_model();
  const glm::mat4 inverse = glm::inverse(app.view_projection() * model);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = inverse[c][r];  // GLM is column-major
  std::vector<std::array<double, 2>> pts;
  for (const glm::vec2& p : screen) pts.push_back({p.x, p.y});
  const glm::vec3 local = glm::vec3(glm::inverse(model) * glm::vec4(through, 1.0f));
  const glm::vec2 size = app.canvas_css_size();
  return unproject_stroke(pts, size.x, size.y, m, Vec3(local.x, local.y, local.z));
}

bool cover_pointer(App& app, PointerPhase phase, PointerKind, float x, float y, int button) {
  SceneView& sv = app.scene();
  PartDrag& drag = sv.part_drag();
  CoverStroke& stroke = sv.stroke();
  if (phase == PointerPhase::down) {
    if (button != 0 || app.over_panel(x, y) || ImGui::GetIO().WantCaptureMouse || sv.jobs().busy() || drag.active() || stroke.active()) return false;
    if (!begin_press(app, sv, x, y)) return false;
    app.end_hover();
    return true;
  }
  if (!drag.active() && !stroke.active()) return false;
  if (phase == PointerPhase::leave) return true;  // the canvas keeps the pointer captured
  if (phase == PointerPhase::move) {
    g_press.moved = g_press.moved || glm::length(glm::vec2(x, y) - g_press.at) > kClickSlop;
    if (drag.active() && g_press.moved && g_press.ring >= 0) {
      if (const auto angle = gizmo_ring_angle(g_press.gizmo, projection(app), g_press.ring, {x, y})) {
        g_press.turned += std::remainder(*angle - g_press.ring_angle, 2 * std::numbers::pi);
        g_press.ring_angle = *angle;
        drag.aim_turn(g_press.ring, g_press.turned * 180 / std::numbers::pi);
      }
    } else if (drag.active() && g_press.moved && drag.kind() == PartDragKind::handle) {
      Vec3 d = Vec3::Zero();
      d[g_press.axis] = gizmo_offset(g_press.gizmo, projection(app), g_press.axis, g_press.at, {x, y});
      drag.aim(d);
    } else if (drag.active() && g_press.moved) {
      const glm::vec3 d = app.unproject(x, y, g_press.depth) - app.unproject(g_press.at.x, g_press.at.y, g_press.depth);
      drag.aim(Vec3(d.x, d.y, d.z));
    }
    if (stroke.active()) {
      const float depth = stroke.kind == StrokeKind::tube ? app.project(stroke.through).z : kLassoDepth;
      stroke.add({x, y}, app.unproject(x, y, depth));
    }
    return true;
  }
  const bool released = phase == PointerPhase::up;
  if (drag.active()) {
    if (drag.end(sv.scene(), sv.jobs(), !released || !g_press.moved)) sv.sync_gpu();
    if (released && !g_press.moved) app.pick(x, y, false);  // a click on the part
    return true;
  }
  end_stroke(app, sv, released, x, y);
  return true;
}

}  // namespace bcs::web
