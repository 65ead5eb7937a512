// SceneView: fibers of picked points, tool clicks on the base, hover.
#include "web/scene/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numeric>
#include <set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "core/common/error.h"
#include "core/cover/cover_layout.h"
#include "core/cover/edit_cut_graph.h"
#include "core/field/rosy_field.h"
#include "core/mesh/geometry.h"
#include "web/render/palette.h"
#include "web/scene/scene_view_detail.h"

namespace bcs::web {

using namespace scene_detail;

void SceneView::add_fiber_points_for_vertex(Fiber& fb, int v) const {
  // Each lift of v is drawn on one layer holding it (the first met walking v's fan).
  const BranchedCover& c = scene_->cover().cover;
  const SurfaceMesh& b = base();
  std::set<int> seen;
  for (int h : b.outgoing_halfedges(v)) {
    const int f = SurfaceMesh::face_of(h), corner = SurfaceMesh::corner_of(h);
    for (int l = 0; l < c.N; ++l) {
      const int cv = c.mesh.triangle(c.cover_face(l, f))[corner];
      if (!seen.insert(cv).second) continue;
      FiberPoint p;
      p.layer = l;
      p.face = f;
      p.cover_vertex = cv;
      p.direction = c.direction(c.cover_face(l, f));
      p.local = base_position(v);
      fb.points.push_back(p);
    }
  }
}

std::optional<glm::vec3> SceneView::barycentric(int layer_id, int face, const glm::vec3& world) const {
  const auto tri = world_triangle(layer_id, face);
  if (!tri) return std::nullopt;
  const glm::vec3 e0 = (*tri)[1] - (*tri)[0], e1 = (*tri)[2] - (*tri)[0], q = world - (*tri)[0];
  const float d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const float d20 = glm::dot(q, e0), d21 = glm::dot(q, e1), den = d00 * d11 - d01 * d01;
  float bv = den != 0 ? (d11 * d20 - d01 * d21) / den : 1.0f / 3, bw = den != 0 ? (d00 * d21 - d01 * d20) / den : 1.0f / 3;
  bv = std::clamp(bv, 0.0f, 1.0f), bw = std::clamp(bw, 0.0f, 1.0f - bv);
  return glm::vec3(1.0f - bv - bw, bv, bw);
}

int SceneView::nearest_edge(int face, const glm::vec3& bary) const {
  // The side opposite the corner with the smallest weight; side i runs from corner i to i + 1.
  int c = 0;
  for (int i = 1; i < 3; ++i)
    if (bary[i] < bary[c]) c = i;
  return base().edge(SurfaceMesh::halfedge(face, (c + 1) % 3));
}

bool SceneView::on_pick(int layer_id, int face, const glm::vec3& world) {
  if (dragging()) return true;
  if (!world_triangle(layer_id, face)) return false;
  if (tool == SceneTool::edit_cut && layer_id == 0) {
    const int e = nearest_edge(face, *barycentric(0, face, world));
    run([&](Scene& s) { s.edit_cut_graph_at(face, e); });
    return true;
  }
  if (tool != SceneTool::fibers && layer_id == 0) {
    const int v = nearest_vertex(face, world);
    if (!pending_) {
      pending_ = v;
      return true;
    }
    const int a = *pending_;
    pending_.reset();
    const SceneTool t = tool;
    run([&](Scene& s) {
      const int ka = k_at(s.params().singularities, a);
      switch (t) {
        case SceneTool::place_pair: s.add_pair(a, v); break;
        case SceneTool::remove_pair: s.remove_pair(a, v); break;
        case SceneTool::merge: s.merge_singularities(a, v); break;
        case SceneTool::split: s.split_singularity(a, ka > 0 ? 1 : -1, v); break;
        default: break;
      }
    });
    return true;
  }
  fiber_ = fiber_at(layer_id, face, world);
  return false;
}

bool SceneView::pin_base_fiber(int vertex, int face) {
  const SurfaceMesh& b = base();
  glm::vec3 world;
  if (vertex >= 0) {
    if (vertex >= b.num_vertices()) return false;
    face = SurfaceMesh::face_of(b.outgoing_halfedges(vertex).front());
    world = glm::vec3(model(0) * glm::vec4(base_position(vertex), 1.0f));
  } else {
    const auto tri = world_triangle(0, face);
    if (!tri) return false;
    world = ((*tri)[0] + (*tri)[1] + (*tri)[2]) / 3.0f;
  }
  fiber_ = fiber_at(0, face, world);
  return fiber_.has_value();
}

std::optional<Fiber> SceneView::fiber_at(int layer_id, int face, const glm::vec3& world) const {
  const auto b = barycentric(layer_id, face, world);
  if (!b) return std::nullopt;
  const glm::vec3 bary = *b;
  Fiber fb;
  fb.from = layer_id == 0 ? "base" : "cover";
  fb.base_face = face;
  fb.bary = bary;
  const auto& t = base().triangle(face);
  const glm::vec3 local = bary.x * base_position(t[0]) + bary.y * base_position(t[1]) + bary.z * base_position(t[2]);
  const BranchedCover& c = scene_->cover().cover;
  // Near a corner (within the inner quarter of the face towards it) the fiber is that vertex's.
  int corner = 0;
  for (int i = 1; i < 3; ++i)
    if (bary[i] > bary[corner]) corner = i;
  const bool at_vertex = bary[corner] > 0.75f;
  if (at_vertex) {
    fb.base_vertex = t[corner];
    fb.k = scene_->cover().safe.k[t[corner]];
  }
  if (layer_id == 0) {
    if (at_vertex) {
      add_fiber_points_for_vertex(fb, t[corner]);
    } else {
      for (int l = 0; l < c.N; ++l) {
        FiberPoint p;
        p.layer = l;
        p.face = face;
        p.direction = c.direction(c.cover_face(l, face));
        p.local = local;
        fb.points.push_back(p);
      }
    }
  } else {
    FiberPoint own;
    own.layer = layer_id - 1;
    own.face = face;
    own.direction = c.direction(c.cover_face(layer_id - 1, face));
    own.local = at_vertex ? base_position(t[corner]) : local;
    if (at_vertex) own.cover_vertex = c.mesh.triangle(c.cover_face(layer_id - 1, face))[corner];
    FiberPoint on_base;
    on_base.face = face;
    on_base.local = own.local;
    fb.points = {on_base, own};
  }
  return fb;
}

bool SceneView::on_hover(int vertex, int layer_id, int face, const glm::vec3& world, int cover_vertex) {
  const std::optional<Hover> before = hover_;
  const bool had_fiber = hover_fiber_.has_value();
  hover_.reset();
  hover_fiber_.reset();
  const VerifiedCover& cs = scene_->cover();
  if (cover_vertex >= 0) {
    // The measured lifted index of that cover vertex, from the verification report.
    for (const auto& r : cs.report.ramification)
      for (size_t i = 0; i < r.cover_vertices.size(); ++i)
        if (r.cover_vertices[i] == cover_vertex) {
          Hover h;
          h.kind = "ramification";
          h.vertex = r.base_vertex;
          h.k = r.k;
          h.cover_vertex = cover_vertex;
          h.e = r.e;
          h.lifted = i < r.lifted_index.size() ? r.lifted_index[i] : r.expected_lifted_index;
          hover_ = h;
        }
  } else if (vertex >= 0 && vertex < base().num_vertices()) {
    Hover h;
    h.kind = "singularity";
    h.layer = 0;
    h.vertex = vertex;
    h.k = cs.safe.k[vertex];
    hover_ = h;
  } else if (const auto bary = barycentric(layer_id, face, world)) {
    Hover h;
    h.kind = "point";
    h.layer = layer_id;
    h.face = face;
    if (layer_id == 0) {
      const int e = nearest_edge(face, *bary);
      const float to_edge = std::min({bary->x, bary->y, bary->z});
      const bool shown = (show_essential && cs.cut.layer_gap[e] != 0) || (show_cut_graph && !cs.cut.in_tree[e]);
      if (step < 0 && to_edge < 0.2f && (shown || tool == SceneTool::edit_cut)) {
        h.kind = "edge";
        h.edge = e;
        for (int i = 0; i < 3; ++i)
          if (base().edge(SurfaceMesh::halfedge(face, i)) == e) h.gap = cs.cut.crossing_layer_gap(base(), SurfaceMesh::halfedge(face, i));
      }
      if (tool == SceneTool::edit_cut) {
        try {
          const CutGraphEdit edit = cut_graph_edit_at(base(), cs.cut, face, e);
          apply_cut_graph_edit(base(), cs.cut, cs.safe.k, edit);  // refusals say why before the click
          h.click = edit.kind == CutGraphEditKind::replace_edge_by_two ? "click: replace this edge by the face's other two"
                                                                       : "click: join the face's two essential edges over this one";
        } catch (const Error& err) {
          h.click = err.what();
        }
      }
    }
    hover_ = h;
    if (tool == SceneTool::fibers && !fiber_) hover_fiber_ = fiber_at(layer_id, face, world);
  }
  auto same = [](const std::optional<Hover>& a, const std::optional<Hover>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->kind == b->kind && a->layer == b->layer && a->vertex == b->vertex && a->edge == b->edge &&
                  a->face == b->face && a->click == b->click && a->cover_vertex == b->cover_vertex);
  };
  return !same(before, hover_) || had_fiber || hover_fiber_.has_value();
}

std::string SceneView::hover_text() const {
  if (!hover_) return "";
  const Hover& h = *hover_;
  const int N = scene_->params().N;
  char buf[256];
  if (h.kind == "singularity") {
    const int g = std::gcd(std::abs(h.k), N);
    std::string reduced;
    if (g > 1) reduced = " (" + std::string(h.k > 0 ? "+" : "-") + std::to_string(std::abs(h.k) / g) + (N / g == 1 ? "" : "/" + std::to_string(N / g)) + ")";
    std::snprintf(buf, sizeof buf, "vertex %d: index %+d/%d%s; over it %d cover point%s, each joining %d sheet%s", h.vertex,
                  h.k, N, reduced.c_str(), g, g == 1 ? "" : "s", N / g, N / g == 1 ? "" : "s");
    return buf;
  }
  if (h.kind == "ramification") {
    std::snprintf(buf, sizeof buf,
                  "cover vertex %d over vertex %d (index %+d/%d): %d sheets meet, cone angle %d x 2pi; lifted index %d",
                  h.cover_vertex, h.vertex, h.k, N, h.e, h.e, h.lifted);
    return buf;
  }
  if (h.kind != "edge" && h.click.empty()) return "";
  std::string out;
  if (h.kind == "edge") {
    const int t = base().tail(base().edge_halfedge(h.edge)), w = base().head(base().edge_halfedge(h.edge));
    if (h.gap == 0) {
      std::snprintf(buf, sizeof buf, "cut-graph edge %d-%d: gap 0 (not essential)", t, w);
    } else {
      std::snprintf(buf, sizeof buf, "essential edge %d-%d: gap %d (layer l here meets layer l%+d across)", t, w, h.gap,
                    h.gap);
    }
    out = buf;
  }
  if (!h.click.empty()) out += (out.empty() ? "" : "\n") + h.click;
  return out;
}

}  // namespace bcs::web
