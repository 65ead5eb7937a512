#include "web/scene/scene_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "core/cover/edit_cut_graph.h"
#include "core/field/rosy_field.h"
#include "core/field/singularity_edits.h"
#include "core/mesh/geometry.h"
#include "web/render/glm_vec.h"
#include "web/render/palette.h"
#include "web/scene/handle_gizmo.h"
#include "web/scene/scene_view.h"

namespace bcs::web {

int direction_face_stride(int faces) { return std::max(1, (faces + kMaxDirectionFaces - 1) / kMaxDirectionFaces); }

namespace {

// Index sign colours (Okabe-Ito): positive vermillion, negative blue; bigger for higher order.
constexpr glm::vec4 kPositive{0.835f, 0.369f, 0.0f, 1.0f}, kNegative{0.0f, 0.447f, 0.698f, 1.0f};
glm::vec4 sign_colour(int k) { return k > 0 ? kPositive : kNegative; }
float order_size(int k) { return 9.0f + 4.0f * float(std::min(std::abs(k), 4)); }
constexpr glm::vec4 kCutGraph{0.35f, 0.35f, 0.40f, 1.0f}, kEssential{0.80f, 0.10f, 0.45f, 1.0f};
constexpr glm::vec4 kStitched{0.0f, 0.62f, 0.45f, 1.0f}, kInk{0.12f, 0.12f, 0.14f, 1.0f}, kArrow{0.05f, 0.05f, 0.05f, 1.0f};

void line(OverlayBatch& b, const glm::vec3& p, const glm::vec3& q, const glm::vec4& colour) {
  b.lines.push_back({p, colour, 1});
  b.lines.push_back({q, colour, 1});
}
void edge_line(OverlayBatch& b, const SurfaceMesh& m, int e, const glm::vec4& colour) {
  const int h = m.edge_halfedge(e);
  line(b, to_glm(m.position(m.tail(h))), to_glm(m.position(m.head(h))), colour);
}

// The finished cover's glyphs on the base: cut graphs, loops, singularities, drag and pending.
void base_glyphs(const SceneView& sv, OverlayBatch& b) {
  const Scene& scene = sv.scene();
  const FieldStage& fs = scene.field();
  const SurfaceMesh& fm = fs.mesh;
  const SurfaceMesh& bm = scene.cover_base();
  const CutGraph& cut = scene.cover().cut;
  const bool finished = sv.construction().step < 0;
  if (sv.overlay.cut_graph && finished)
    for (int e : cut_graph_edges(bm, cut)) edge_line(b, bm, e, kCutGraph);
  if (sv.overlay.essential && finished)
    for (int e : essential_cut_graph_edges(cut)) edge_line(b, bm, e, kEssential);
  if (sv.overlay.generators && finished)
    for (size_t i = 0; i < fs.generators.size(); ++i) {
      const glm::vec4 colour(palette_colour(int(i) + 2), 1.0f);
      for (int h : fs.generators[i].halfedges) {
        const glm::vec3 mid = to_glm(0.5 * (fm.position(fm.tail(h)) + fm.position(fm.head(h))));
        line(b, to_glm(face_centroid(fm, SurfaceMesh::face_of(h))), mid, colour);
        line(b, mid, to_glm(face_centroid(fm, SurfaceMesh::face_of(fm.twin(h)))), colour);
      }
    }
  const SingularityDrag& drag = sv.drag();
  if (sv.overlay.glyphs)
    for (const auto& s : fs.analysis.singularities) {
      glm::vec4 colour = sign_colour(s.k);
      if (drag.at() == s.vertex && drag.target() != drag.at()) colour.w = 0.35f;  // the move waits for the release
      b.points.push_back({to_glm(fm.position(s.vertex)), colour, order_size(s.k)});
    }
  if (drag.previewing() && drag.target() < fm.num_vertices())
    b.points.push_back({to_glm(fm.position(drag.target())), sign_colour(k_at(scene.params().singularities, drag.at())), 14});
  if (const auto& pending = sv.picks().pending; pending && *pending < fm.num_vertices())
    b.points.push_back({to_glm(fm.position(*pending)), {0.94f, 0.89f, 0.26f, 1.0f}, 14});
}

// A construction step up to cutting open, on the base: growth, then the cut graphs.
void step_glyphs(const SceneView& sv, OverlayBatch& b) {
  const ConstructionView& cv = sv.construction();
  const ConstructionSteps& steps = cv.steps(sv.scene());
  const SurfaceMesh& bm = sv.scene().cover_base();
  const int F = bm.num_faces();
  if (cv.step < ConstructionView::kCutGraphStep) {
    const int reached = cv.faces_reached(static_cast<int>(steps.seeds.size()), F);
    for (int i = 0; i < std::min(reached, F); ++i) {
      const int f = steps.growth_order[i];
      const bool seed = std::find(steps.seeds.begin(), steps.seeds.end(), f) != steps.seeds.end();
      b.points.push_back({to_glm(face_centroid(bm, f)), glm::vec4(palette_colour(steps.offset[f]), 1.0f), seed ? 16.0f : 5.0f});
    }
    return;
  }
  if (cv.step == ConstructionView::kCutGraphStep)
    for (int e : steps.cut_edges) edge_line(b, bm, e, kCutGraph);
  else
    for (int e : steps.essential_edges) edge_line(b, bm, e, kEssential);
}

// Stitching (from the replicate step on): essential edges on every layer, stitched ones green.
void stitch_glyphs(const SceneView& sv, std::vector<OverlayBatch>& layers) {
  const ConstructionSteps& steps = sv.construction().steps(sv.scene());
  const SurfaceMesh& bm = sv.scene().cover_base();
  const int total = static_cast<int>(steps.stitch_order.size());
  const int done = sv.construction().edges_stitched(total);
  for (int i = 0; i < total; ++i)
    for (auto& lb : layers) edge_line(lb, bm, steps.stitch_order[i], i < done ? kStitched : kEssential);
}

void direction_glyphs(const SceneView& sv, OverlayBatch& base_batch, std::vector<OverlayBatch>& layers) {
  const VerifiedCover& vc = sv.scene().cover();
  const SurfaceMesh& bm = vc.safe.mesh;
  const BranchedCover& c = vc.cover;
  const FaceFrames& frames = sv.surfaces().frames();
  const float len = 0.35f * static_cast<float>(mean_edge_length(bm));
  const bool built = sv.construction().cover_built();
  const bool base_shown = sv.layout().base_drawn(built), cover_shown = sv.layout().cover_drawn(built);
  const int stride = direction_face_stride(bm.num_faces());
  for (int f = 0; f < bm.num_faces(); f += stride) {
    const glm::vec3 centre = to_glm(face_centroid(bm, f));
    if (base_shown)
      for (int j = 0; j < c.N; ++j) line(base_batch, centre, centre + len * to_glm(rosy_direction(frames, vc.safe.field, f, j)), kInk);
    if (cover_shown)
      for (int l = 0; l < c.N; ++l) {
        const glm::vec3 tip = centre + len * to_glm(rosy_direction(frames, vc.safe.field, f, c.direction(c.cover_face(l, f))));
        line(layers[l], centre, tip, kInk);
        layers[l].points.push_back({tip, kInk, 3});  // the head: a lifted field has one direction
      }
  }
}

// Tangent vector `v` of cover face `cf`'s base face carried onto the face at `positions` (the
// linear map of the base triangle's edges onto its own), unit length: on a realization the
// direction the realized face carries. The base triangle's own vector where they coincide.
Vec3 pushed_forward(const VerifiedCover& vc, const std::vector<Vec3>& positions, int cf, const Vec3& v) {
  const auto& bt = vc.safe.mesh.triangle(vc.cover.base_face(cf));
  const auto& ct = vc.cover.mesh.triangle(cf);
  const Vec3 e1 = vc.safe.mesh.position(bt[1]) - vc.safe.mesh.position(bt[0]), e2 = vc.safe.mesh.position(bt[2]) - vc.safe.mesh.position(bt[0]);
  const double a11 = e1.dot(e1), a12 = e1.dot(e2), a22 = e2.dot(e2), det = a11 * a22 - a12 * a12;
  if (!(det > 0)) return v;
  const double b1 = v.dot(e1), b2 = v.dot(e2);
  const double x = (a22 * b1 - a12 * b2) / det, y = (a11 * b2 - a12 * b1) / det;
  const Vec3 w = x * (positions[ct[1]] - positions[ct[0]]) + y * (positions[ct[2]] - positions[ct[0]]);
  return w.norm() > 0 ? Vec3(w.normalized()) : v;
}

// The fiber: its points, and on cover points an arrow along the direction they carry.
void fiber_glyphs(const SceneView& sv, const Fiber& fb, bool pinned, float d, OverlayBatch& base_batch,
                  std::vector<OverlayBatch>& layers) {
  const VerifiedCover& vc = sv.drawn_cover();  // on a realization, its points where it draws them
  const glm::vec4 mark(0.95f, 0.95f, 0.95f, pinned ? 1.0f : 0.8f);
  for (const FiberPoint& p : fb.points) {
    OverlayBatch& tb = p.layer < 0 ? base_batch : layers[p.layer];
    const glm::vec3 at = fiber_point_position(vc, sv.drawn_positions(), fb, p);
    tb.points.push_back({at, mark, 12});
    if (p.layer >= 0 && p.direction >= 0) {
      const Vec3 dir = pushed_forward(vc, sv.drawn_positions(), p.cover_face,
                                      rosy_direction(sv.surfaces().frames(), vc.safe.field, p.base_face, p.direction));
      const glm::vec3 tip = at + 0.06f * d * to_glm(dir);
      line(tb, at, tip, kArrow);
      tb.points.push_back({tip, kArrow, 5});
    }
  }
}

// The traced loop (loop_trace.h): on the cover the whole loop, faint, and the part passed in
// the colours of the sheets it passed; on the base the shadow of that part, in the same
// colours, so each turn round the base point shows the sheet it was made on; a marker on both.
// Samples are drawn as dots as well as joined: GL lines are one pixel wide.
void loop_glyphs(const SceneView& sv, OverlayBatch& base_batch, std::vector<OverlayBatch>& layers) {
  const RamificationLoop* loop = sv.loop_trace.loop(sv.scene());
  if (!loop) return;
  const RealizationStage& r = sv.scene().realization();
  const BranchedCover& c = r.cover->cover;
  const std::vector<Vec3> on_cover = loop_points(*loop, c.mesh, r.positions());
  const std::vector<Vec3> shadow = loop_shadow(*loop, c, r.cover->safe.mesh);
  const int n = static_cast<int>(on_cover.size());
  const double at = *sv.loop_trace.at();
  const int marker = std::min(n - 1, static_cast<int>(at * n));
  const bool built = sv.construction().cover_built();
  const bool base_shown = sv.layout().base_drawn(built), cover_shown = sv.layout().cover_drawn(built);
  constexpr glm::vec4 kAhead{0.92f, 0.92f, 0.92f, 0.55f}, kMarker{0.98f, 0.98f, 0.98f, 1.0f};
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n, l = c.layer(loop->face[i]);
    const bool passed = i < marker || at >= 1;
    const glm::vec4 colour = passed ? glm::vec4(palette_colour(l), 1.0f) : kAhead;
    // The layers share one model matrix when the cover is realized: a segment into the next
    // sheet is drawn with its first point's layer.
    if (cover_shown) {
      line(layers[l], to_glm(on_cover[i]), to_glm(on_cover[j]), colour);
      layers[l].points.push_back({to_glm(on_cover[i]), colour, passed ? 5.0f : 3.0f});
    }
    if (base_shown && passed) {
      line(base_batch, to_glm(shadow[i]), to_glm(shadow[j]), colour);
      base_batch.points.push_back({to_glm(shadow[i]), colour, 5.0f});
    }
  }
  if (cover_shown) layers[c.layer(loop->face[marker])].points.push_back({to_glm(on_cover[marker]), kMarker, 14.0f});
  if (base_shown) base_batch.points.push_back({to_glm(shadow[marker]), kMarker, 14.0f});
}

// The cover tools: the selected handle triangles outlined on their layers, the stroke being
// drawn (a tube's new path or a lasso) in the world.
constexpr glm::vec4 kSelected{0.94f, 0.89f, 0.26f, 1.0f}, kStroke{0.94f, 0.89f, 0.26f, 1.0f};
void cover_tool_glyphs(const SceneView& sv, std::vector<OverlayBatch>& layers, OverlayBatch& world) {
  const RealizationStage& r = sv.scene().realization();
  const BranchedCover& c = r.cover->cover;
  const std::vector<Vec3>& at = sv.realized() ? r.positions() : c.mesh.positions();
  for (int cf : sv.selection().faces()) {
    if (cf < 0 || cf >= c.mesh.num_faces() || cf / c.base_faces >= static_cast<int>(layers.size())) continue;
    const auto& tri = c.mesh.triangle(cf);
    OverlayBatch& b = layers[cf / c.base_faces];
    for (int k = 0; k < 3; ++k) line(b, to_glm(at[tri[k]]), to_glm(at[tri[(k + 1) % 3]]), kSelected);
  }
  if (const auto g = handle_gizmo(sv)) {  // the active handle's arrows and rings: x, y, z
    const glm::vec4 axis_colour[3] = {{0.84f, 0.19f, 0.15f, 1}, {0.20f, 0.66f, 0.22f, 1}, {0.18f, 0.40f, 0.90f, 1}};
    for (int a = 0; a < 3; ++a) {
      line(world, g->centre, g->tip(a), axis_colour[a]);
      world.points.push_back({g->tip(a), axis_colour[a], 11});
      constexpr int kSegments = 64;  // the ring that turns the handle about this axis
      for (int i = 0; i < kSegments; ++i)
        line(world, g->ring_point(a, 2 * std::numbers::pi_v<float> * i / kSegments),
             g->ring_point(a, 2 * std::numbers::pi_v<float> * (i + 1) / kSegments), axis_colour[a]);
    }
    world.points.push_back({g->centre, kSelected, 8});
  }
  const std::vector<glm::vec3>& p = sv.stroke().world;
  for (size_t i = 1; sv.stroke().active() && i < p.size(); ++i) line(world, p[i - 1], p[i], kStroke);
}

}  // namespace

void draw_scene_overlay(const SceneView& sv, OverlayPass& pass, const FrameView& view) {
  if (sv.surfaces().empty()) return;
  const ConstructionView& cv = sv.construction();
  const bool built = cv.cover_built();
  const int N = sv.scene().cover().cover.N;
  OverlayBatch base_batch;
  base_batch.model = sv.model(0);
  if (sv.layout().base_drawn(built)) {
    base_glyphs(sv, base_batch);
    if (cv.step >= 0) step_glyphs(sv, base_batch);
  }
  std::vector<OverlayBatch> layers(N);
  for (int l = 0; l < N; ++l) layers[l].model = sv.model(1 + l);
  if (sv.layout().cover_drawn(built)) {
    if (sv.overlay.glyphs && cv.step < 0)  // ramification points: each lift on one layer holding it
      for (const auto& g : sv.ramification_glyphs()) layers[g.layer].points.push_back({g.local, sign_colour(g.k), order_size(g.k)});
    if (cv.step >= ConstructionView::kReplicateStep) stitch_glyphs(sv, layers);
  }
  if (sv.overlay.directions) direction_glyphs(sv, base_batch, layers);
  if (cv.step < 0) loop_glyphs(sv, base_batch, layers);
  const float d = 2.0f * bounding_sphere(sv.scene().cover_base()).radius;
  if (const auto& shown = sv.picks().shown_fiber(); shown && fiber_fits(sv.drawn_cover(), *shown)) fiber_glyphs(sv, *shown, sv.picks().fiber.has_value(), d, base_batch, layers);
  OverlayBatch world;  // identity model
  if (sv.layout().cover_drawn(built)) cover_tool_glyphs(sv, layers, world);
  std::vector<OverlayBatch> batches;
  batches.push_back(std::move(base_batch));
  for (auto& lb : layers) batches.push_back(std::move(lb));
  batches.push_back(std::move(world));
  pass.draw(batches, view, 0.004f * d);
}

}  // namespace bcs::web
