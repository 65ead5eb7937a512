#include "web/scene/scene_picking.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "core/common/error.h"
#include "core/cover/edit_cut_graph.h"
#include "web/render/glm_vec.h"

namespace bcs::web {

bool same_hover(const std::optional<Hover>& a, const std::optional<Hover>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->kind == b->kind && a->surface == b->surface && a->vertex == b->vertex && a->edge == b->edge &&
                a->face == b->face && a->click == b->click && a->cover_vertex == b->cover_vertex);
}

std::optional<Hover> ramification_hover(const CoverReport& report, int cover_vertex) {
  std::optional<Hover> out;
  for (const auto& r : report.ramification)
    for (size_t i = 0; i < r.cover_vertices.size(); ++i)
      if (r.cover_vertices[i] == cover_vertex) {
        Hover h;
        h.kind = HoverKind::ramification;
        h.vertex = r.base_vertex;
        h.k = r.k;
        h.cover_vertex = cover_vertex;
        h.e = r.e;
        h.lifted = i < r.lifted_index.size() ? r.lifted_index[i] : r.expected_lifted_index;
        out = h;
      }
  return out;
}

Hover singularity_hover(const VerifiedCover& vc, int vertex) {
  Hover h;
  h.kind = HoverKind::singularity;
  h.surface = 0;
  h.vertex = vertex;
  h.k = vc.safe.k[vertex];
  return h;
}

int nearest_edge(const SurfaceMesh& base, int face, const std::array<double, 3>& bary) {
  // The side opposite the corner with the smallest weight; side i runs from corner i to i + 1.
  int c = 0;
  for (int i = 1; i < 3; ++i)
    if (bary[i] < bary[c]) c = i;
  return base.edge(SurfaceMesh::halfedge(face, (c + 1) % 3));
}

namespace {
// What a click beside `e` in `face` would do with the cut-graph tool, or why it cannot.
std::string cut_click_text(const VerifiedCover& vc, int face, int e) {
  try {
    const CutGraphEdit edit = cut_graph_edit_at(vc.safe.mesh, vc.cut, face, e);
    apply_cut_graph_edit(vc.safe.mesh, vc.cut, vc.safe.k, edit);  // refusals say why before the click
    return edit.kind == CutGraphEditKind::replace_edge_by_two ? "click: replace this edge by the face's other two"
                                                              : "click: join the face's two essential edges over this one";
  } catch (const Error& err) {
    return err.what();
  }
}
}  // namespace

Hover point_hover(const VerifiedCover& vc, int surface, int face, const std::array<double, 3>& bary, const EdgeHoverRules& rules) {
  Hover h;
  h.kind = HoverKind::point;
  h.surface = surface;
  h.face = face;
  if (surface != 0) return h;
  const SurfaceMesh& base = vc.safe.mesh;
  const int e = nearest_edge(base, face, bary);
  const double to_edge = std::min({bary[0], bary[1], bary[2]});
  const bool shown = (rules.essential_shown && vc.cut.layer_gap[e] != 0) || (rules.cut_graph_shown && !vc.cut.in_tree[e]);
  if (!rules.construction_shown && to_edge < 0.2 && (shown || rules.cut_tool)) {
    h.kind = HoverKind::edge;
    h.edge = e;
    for (int i = 0; i < 3; ++i)
      if (base.edge(SurfaceMesh::halfedge(face, i)) == e) h.gap = vc.cut.crossing_layer_gap(base, SurfaceMesh::halfedge(face, i));
  }
  if (rules.cut_tool) h.click = cut_click_text(vc, face, e);
  return h;
}

Hover part_hover(const CoverPart& p, int surface, SceneTool tool) {
  Hover h;
  h.kind = HoverKind::part;
  h.surface = surface;
  h.face = p.cover_face;
  h.part = p;
  const bool station = p.part == RealizedPart::station, tube = p.part == RealizedPart::tube;
  if (tool == SceneTool::select_handles) h.click = "click: select or drop this triangle; drag: a lasso";
  else if (station && (tool == SceneTool::fibers || tool == SceneTool::move_layers)) h.click = "drag to move this station";
  else if (tube && tool == SceneTool::reroute_tube) h.click = "press and draw the tube's new path";
  else if (p.part == RealizedPart::layer && tool == SceneTool::move_layers) h.click = "drag to move this layer";
  return h;
}

std::string hover_text(const Hover& h, const SurfaceMesh& base, int N) {
  char buf[256];
  if (h.kind == HoverKind::part && h.part) {
    const CoverPart& p = *h.part;
    if (p.part == RealizedPart::station)
      std::snprintf(buf, sizeof buf, "docking station %d: the lift of a disk round cut-graph component %d", p.component, p.component);
    else if (p.part == RealizedPart::tube)
      std::snprintf(buf, sizeof buf, "tube from layer %d to docking station %d", p.layer, p.component);
    else std::snprintf(buf, sizeof buf, "layer %d", p.layer);
    return std::string(buf) + (h.click.empty() ? "" : "\n" + h.click);
  }
  if (h.kind == HoverKind::singularity) {
    const int g = std::gcd(std::abs(h.k), N);
    std::string reduced;
    if (g > 1)
      reduced = " (" + std::string(h.k > 0 ? "+" : "-") + std::to_string(std::abs(h.k) / g) +
                (N / g == 1 ? "" : "/" + std::to_string(N / g)) + ")";
    std::snprintf(buf, sizeof buf, "vertex %d: index %+d/%d%s; over it %d cover point%s, each joining %d sheet%s", h.vertex,
                  h.k, N, reduced.c_str(), g, g == 1 ? "" : "s", N / g, N / g == 1 ? "" : "s");
    return buf;
  }
  if (h.kind == HoverKind::ramification) {
    std::snprintf(buf, sizeof buf,
                  "cover vertex %d over vertex %d (index %+d/%d): %d sheets meet, cone angle %d x 2pi; lifted index %d",
                  h.cover_vertex, h.vertex, h.k, N, h.e, h.e, h.lifted);
    return buf;
  }
  std::string out;
  if (h.kind == HoverKind::edge) {
    const int t = base.tail(base.edge_halfedge(h.edge)), w = base.head(base.edge_halfedge(h.edge));
    if (h.gap == 0) std::snprintf(buf, sizeof buf, "cut-graph edge %d-%d: gap 0 (not essential)", t, w);
    else std::snprintf(buf, sizeof buf, "essential edge %d-%d: gap %d (layer l here meets layer l%+d across)", t, w, h.gap, h.gap);
    out = buf;
  }
  if (!h.click.empty()) out += (out.empty() ? "" : "\n") + h.click;
  return out;
}

std::array<double, 3> barycentric(const std::array<glm::vec3, 3>& tri, const glm::vec3& p) {
  const glm::vec3 e0 = tri[1] - tri[0], e1 = tri[2] - tri[0], q = p - tri[0];
  const float d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const float d20 = glm::dot(q, e0), d21 = glm::dot(q, e1), den = d00 * d11 - d01 * d01;
  float bv = den != 0 ? (d11 * d20 - d01 * d21) / den : 1.0f / 3, bw = den != 0 ? (d00 * d21 - d01 * d20) / den : 1.0f / 3;
  bv = std::clamp(bv, 0.0f, 1.0f), bw = std::clamp(bw, 0.0f, 1.0f - bv);
  return {1.0f - bv - bw, bv, bw};
}

bool fiber_fits(const VerifiedCover& vc, const Fiber& fb) {
  const auto in = [](int id, int n) { return id >= -1 && id < n; };
  if (fb.base_face < 0 || !in(fb.base_face, vc.safe.mesh.num_faces()) || !in(fb.base_vertex, vc.safe.mesh.num_vertices())) return false;
  for (const FiberPoint& p : fb.points)
    if (!in(p.layer, vc.cover.N) || !in(p.base_face, vc.safe.mesh.num_faces()) || !in(p.cover_face, vc.cover.mesh.num_faces()) ||
        !in(p.cover_vertex, vc.cover.mesh.num_vertices()) || (p.layer >= 0 && p.cover_face < 0))
      return false;
  return true;
}

glm::vec3 fiber_point_position(const VerifiedCover& vc, const std::vector<Vec3>& positions, const Fiber& fb,
                               const FiberPoint& p) {
  const bool on_base = p.layer < 0;
  const auto at = [&](int v) { return on_base ? vc.safe.mesh.position(v) : positions[v]; };
  const auto& tri = on_base ? vc.safe.mesh.triangle(fb.base_face) : vc.cover.mesh.triangle(p.cover_face);
  if (fb.base_vertex >= 0) {  // the vertex's fiber: on the layers each lift, on the base the vertex
    if (p.cover_vertex >= 0) return to_glm(at(p.cover_vertex));
    for (int c = 0; c < 3; ++c)
      if (vc.safe.mesh.triangle(fb.base_face)[c] == fb.base_vertex) return to_glm(at(tri[c]));
  }
  return to_glm(fb.bary[0] * at(tri[0]) + fb.bary[1] * at(tri[1]) + fb.bary[2] * at(tri[2]));
}

}  // namespace bcs::web
