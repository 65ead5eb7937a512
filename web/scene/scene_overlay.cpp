// SceneView: the overlay glyphs (singularities, ramification points, cut graphs, loops,
// construction steps, per-face directions, the fiber).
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

void SceneView::overlay_base(OverlayBatch& b) const {
  const FieldStage& fs = scene_->field();
  const SurfaceMesh& fm = fs.mesh;
  auto line = [&](const Vec3& p, const Vec3& q, glm::vec4 colour) {
    b.lines.push_back({gl(p), colour, 1});
    b.lines.push_back({gl(q), colour, 1});
  };
  const SurfaceMesh& bm = base();
  const CutGraph& cut = scene_->cover().cut;
  if (show_cut_graph && step < 0)
    for (int e : cut_graph_edges(bm, cut)) {
      const int h = bm.edge_halfedge(e);
      line(bm.position(bm.tail(h)), bm.position(bm.head(h)), {0.35f, 0.35f, 0.40f, 1.0f});
    }
  if (show_essential && step < 0)
    for (int e : essential_cut_graph_edges(cut)) {
      const int h = bm.edge_halfedge(e);
      line(bm.position(bm.tail(h)), bm.position(bm.head(h)), {0.80f, 0.10f, 0.45f, 1.0f});
    }
  if (show_generators && step < 0)
    for (size_t i = 0; i < fs.generators.size(); ++i) {
      const glm::vec4 colour(layer_colour(int(i) + 2), 1.0f);
      for (int h : fs.generators[i].halfedges) {
        const Vec3 mid = 0.5 * (fm.position(fm.tail(h)) + fm.position(fm.head(h)));
        line(face_centroid(fm, SurfaceMesh::face_of(h)), mid, colour);
        line(mid, face_centroid(fm, SurfaceMesh::face_of(fm.twin(h))), colour);
      }
    }
  if (show_glyphs)
    for (const auto& s : fs.analysis.singularities) {
      glm::vec4 colour = sign_colour(s.k);
      if (drag_at_ == s.vertex && drag_to_ != drag_at_) colour.w = 0.35f;  // the move waits for the release
      b.points.push_back({gl(fm.position(s.vertex)), colour, order_size(s.k)});
    }
  if (dragging() && drag_to_ >= 0 && drag_to_ != drag_at_ && drag_to_ < fm.num_vertices())
    b.points.push_back({gl(fm.position(drag_to_)), sign_colour(k_at(scene_->params().singularities, drag_at_)), 14});
  if (pending_ && *pending_ < fm.num_vertices())
    b.points.push_back({gl(fm.position(*pending_)), {0.94f, 0.89f, 0.26f, 1.0f}, 14});
}

void SceneView::overlay_steps(OverlayBatch& b) const {
  ensure_steps();
  const SurfaceMesh& bm = base();
  const int F = bm.num_faces();
  auto edge_line = [&](int e, glm::vec4 colour) {
    const int h = bm.edge_halfedge(e);
    b.lines.push_back({gl(bm.position(bm.tail(h))), colour, 1});
    b.lines.push_back({gl(bm.position(bm.head(h))), colour, 1});
  };
  if (step <= kGrowthChunks) {
    const int reached = step == 0 ? static_cast<int>(steps_.seeds.size())
                                  : static_cast<int>(std::ceil(double(F) * step / kGrowthChunks));
    for (int i = 0; i < std::min(reached, F); ++i) {
      const int f = steps_.growth_order[i];
      const bool seed = std::find(steps_.seeds.begin(), steps_.seeds.end(), f) != steps_.seeds.end();
      b.points.push_back({gl(face_centroid(bm, f)), glm::vec4(layer_colour(steps_.offset[f]), 1.0f), seed ? 16.0f : 5.0f});
    }
    return;
  }
  const int s = step - kGrowthChunks;
  if (s == 1)
    for (int e : steps_.cut_edges) edge_line(e, {0.35f, 0.35f, 0.40f, 1.0f});
  if (s >= 2)
    for (int e : steps_.essential_edges) edge_line(e, {0.80f, 0.10f, 0.45f, 1.0f});
}

int SceneView::direction_face_stride() const {
  return std::max(1, (base().num_faces() + kMaxDirectionFaces - 1) / kMaxDirectionFaces);
}

void SceneView::overlay_directions(OverlayBatch& base_batch, std::vector<OverlayBatch>& layer_batches) const {
  const SurfaceMesh& bm = base();
  const VerifiedCover& cs = scene_->cover();
  const BranchedCover& c = cs.cover;
  const float len = 0.35f * static_cast<float>(mean_edge_length(bm));
  const int stride = direction_face_stride();
  const bool cover_built = step < 0 || step > kGrowthChunks + 3;
  const bool base_shown = arrangement != Arrangement::cover_only || !cover_built;
  const bool cover_shown = arrangement != Arrangement::base_only && cover_built;
  const glm::vec4 ink(0.12f, 0.12f, 0.14f, 1.0f);
  for (int f = 0; f < bm.num_faces(); f += stride) {
    const glm::vec3 centre = gl(face_centroid(bm, f));
    if (base_shown)
      for (int j = 0; j < c.N; ++j) {
        base_batch.lines.push_back({centre, ink, 1});
        base_batch.lines.push_back({centre + len * gl(rosy_direction(frames_, cs.safe.field, f, j)), ink, 1});
      }
    if (cover_shown)
      for (int l = 0; l < c.N; ++l) {
        const glm::vec3 tip = centre + len * gl(rosy_direction(frames_, cs.safe.field, f, c.direction(c.cover_face(l, f))));
        layer_batches[l].lines.push_back({centre, ink, 1});
        layer_batches[l].lines.push_back({tip, ink, 1});
        layer_batches[l].points.push_back({tip, ink, 3});  // the head: a lifted field has one direction
      }
  }
}

void SceneView::draw_overlay(OverlayPass& pass, const FrameView& view) const {
  if (!base_gpu_) return;
  std::vector<OverlayBatch> batches;
  const bool cover_built = step < 0 || step > kGrowthChunks + 3;
  OverlayBatch base_batch;
  base_batch.model = model(0);
  if (arrangement != Arrangement::cover_only || !cover_built) {
    overlay_base(base_batch);
    if (step >= 0) overlay_steps(base_batch);
  }
  const BranchedCover& c = scene_->cover().cover;
  const float d = 2.0f * bounding_sphere(base()).radius;
  std::vector<OverlayBatch> layer_batches(c.N);
  for (int l = 0; l < c.N; ++l) layer_batches[l].model = model(1 + l);
  if (cover_built && arrangement != Arrangement::base_only) {
    // Ramification points: each lift on one layer holding it.
    if (show_glyphs && step < 0)
      for (const auto& g : ramification_glyphs())
        layer_batches[g.layer].points.push_back({g.local, sign_colour(g.k), order_size(g.k)});
    // Stitching: essential edges on every layer, stitched ones green.
    if (step > kGrowthChunks + 3) {
      ensure_steps();
      const int s = step - kGrowthChunks - 4;
      const int total = static_cast<int>(steps_.stitch_order.size());
      const int done = static_cast<int>(std::ceil(double(total) * s / kStitchChunks));
      const SurfaceMesh& bm = base();
      for (int i = 0; i < total; ++i) {
        const int h = bm.edge_halfedge(steps_.stitch_order[i]);
        const glm::vec4 colour = i < done ? glm::vec4(0.0f, 0.62f, 0.45f, 1.0f) : glm::vec4(0.80f, 0.10f, 0.45f, 1.0f);
        for (auto& lb : layer_batches) {
          lb.lines.push_back({gl(bm.position(bm.tail(h))), colour, 1});
          lb.lines.push_back({gl(bm.position(bm.head(h))), colour, 1});
        }
      }
    }
  }
  if (show_directions) overlay_directions(base_batch, layer_batches);
  // The fiber: points, and on cover points an arrow along the direction they carry.
  if (const std::optional<Fiber>& shown = fiber_ ? fiber_ : hover_fiber_) {
    const glm::vec4 mark(0.95f, 0.95f, 0.95f, fiber_ ? 1.0f : 0.8f);
    for (const auto& p : shown->points) {
      OverlayBatch& tb = p.layer < 0 ? base_batch : layer_batches[p.layer];
      tb.points.push_back({p.local, mark, 12});
      if (p.layer >= 0 && p.direction >= 0) {
        const Vec3 dir = rosy_direction(frames_, scene_->cover().safe.field, p.face, p.direction);
        const glm::vec3 tip = p.local + 0.06f * d * gl(dir);
        tb.lines.push_back({p.local, {0.05f, 0.05f, 0.05f, 1.0f}, 1});
        tb.lines.push_back({tip, {0.05f, 0.05f, 0.05f, 1.0f}, 1});
        tb.points.push_back({tip, {0.05f, 0.05f, 0.05f, 1.0f}, 5});
      }
    }
  }
  batches.push_back(std::move(base_batch));
  for (auto& lb : layer_batches) batches.push_back(std::move(lb));
  pass.draw(batches, view, 0.004f * d);
}

}  // namespace bcs::web
