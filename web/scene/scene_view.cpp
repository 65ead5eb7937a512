#include "web/scene/scene_view.h"

#include <algorithm>

#include "core/field/singularity_edits.h"
#include "core/scene/cover_export.h"
#include "web/render/glm_vec.h"
#include "web/render/palette.h"

namespace bcs::web {

SceneView::SceneView(SceneJobs::Listener listener)
    : scene_(std::make_unique<Scene>()), jobs_(*scene_, std::move(listener)) {}

void SceneView::set_tool(SceneTool t) {
  tool_ = t;
  picks_.pending.reset();
  if (t == SceneTool::edit_cut) overlay.essential = true;
}

bool SceneView::commit_layout() {
  const LayerLayout l = layout_.layers;
  layout_revision_ = -1;  // refused: the next sync shows the scene's layout again
  return jobs_.run([&](Scene& s) {
    s.edit([&](SceneParams& p) {
      p.realization = l.realization;
      p.explode = l.explode;
      p.layer_transforms = l.transforms;
    });
  });
}

void SceneView::sync_gpu() {
  // A realization that places the vertices itself is measured at once when it is small (its
  // chi, genus and self-intersections are what it shows); frames of an animation between its
  // ends, and larger ones, are measured on request (measureRealization).
  const RealizationStage& r = scene_->realization();
  const InflationParams& a = scene_->params().animation;
  // A part being dragged is measured when it is let go.
  if (realized() && !r.measured() && !jobs_.busy() && !part_drag_.active() &&
      r.cover->cover.mesh.num_faces() <= kMeasureAtOnceFaces &&
      (a.kind == InflationKind::none || a.t == 0 || a.t == 1))
    jobs_.run([](Scene& s) { s.measure_realization(); }, false);
  if (scene_->revision() != layout_revision_) {
    const SceneParams& p = scene_->params();
    layout_.layers = {p.realization, p.explode, p.layer_transforms, realized()};
    layout_revision_ = scene_->revision();
  }
  selection_.follow(scene_->realization().cover.get());
  if (uploaded_revision_ == scene_->revision() && !surfaces_.empty()) return;
  uploaded_revision_ = scene_->revision();
  // Layout-only revisions keep the buffers: DrawnSurfaces compares the cover stage.
  if (!surfaces_.sync(scene_->cover(), realized() ? &scene_->realization() : nullptr)) return;
  picks_.clear();
  construction_.step = std::min(construction_.step, ConstructionView::num_steps() - 1);
}

void SceneView::graphics_lost() {
  surfaces_ = DrawnSurfaces();
  uploaded_revision_ = -1;
}

BoundingSphere SceneView::base_bounds() const { return bounding_sphere(base()); }

glm::mat4 SceneView::model(int surface) const { return layout_.model(surface, base_bounds(), scene_->params().N); }

BoundingSphere SceneView::bounds() const {
  const BoundingSphere b = layout_.bounds(base_bounds(), scene_->params().N);
  if (!realized() || surfaces_.empty() || surfaces_.num_layers() == 0) return b;
  // A realization places the cover itself (a tube layout spreads far past the layers' spheres):
  // the sphere round its positions, as drawn, joins the layout's, so the camera frames and
  // clips it whole.
  const BoundingSphere r = surfaces_.layer(0)->bounds();
  const glm::vec3 c = glm::vec3(realization_model() * glm::vec4(r.centre, 1.0f));
  const float d = glm::length(c - b.centre);
  if (d + r.radius <= b.radius) return b;
  if (d + b.radius <= r.radius) return {c, r.radius};
  const float radius = 0.5f * (d + b.radius + r.radius);
  return {b.centre + (c - b.centre) * ((radius - b.radius) / d), radius};
}

std::vector<SurfaceLayer> SceneView::layers(bool translucent, float opacity) const {
  std::vector<SurfaceLayer> out;
  if (surfaces_.empty()) return out;
  const BoundingSphere b = base_bounds();
  const int N = scene_->params().N;
  auto add = [&](const GpuMesh* mesh, int id, glm::vec3 colour) {
    SurfaceLayer l;
    l.mesh = mesh;
    l.id = id;
    l.model = layout_.model(id, b, N);
    l.colour = colour;
    l.opacity = translucent ? opacity : 1.0f;
    out.push_back(l);
  };
  const bool built = construction_.cover_built();
  if (layout_.base_drawn(built)) add(surfaces_.base(), 0, glm::vec3(0.80f, 0.81f, 0.84f));
  if (layout_.cover_drawn(built)) {
    for (int l = 0; l < surfaces_.num_layers(); ++l)
      add(surfaces_.layer(l), 1 + l, palette_colour(colour_by == CoverColouring::component ? layer_component(l) : l));
    // Docking stations join every layer: neutral, darker than the base so they read as parts.
    if (surfaces_.stations()) add(surfaces_.stations(), 1 + surfaces_.num_layers(), glm::vec3(0.62f, 0.62f, 0.66f));
  }
  return out;
}

int SceneView::layer_component(int layer) const {
  // A layer is the cut-open base, one disk: all of it lies in one component of the cover.
  const BranchedCover& c = scene_->cover().cover;
  return c.component(c.cover_face(layer, 0));
}

std::string SceneView::component_label() const {
  const int n = scene_->cover().report.components;
  return n == 1 ? "cover: connected (1 component)" : "cover: " + std::to_string(n) + " components";
}

const VerifiedCover& SceneView::drawn_cover() const { return realized() ? *scene_->realization().cover : scene_->cover(); }

const std::vector<Vec3>& SceneView::drawn_positions() const {
  return realized() ? scene_->realization().positions() : scene_->cover().cover.mesh.positions();
}

std::optional<std::array<glm::vec3, 3>> SceneView::world_triangle(int surface, int face) const {
  if (surface > 0 && realized()) {  // the realization's cover, at its positions
    const RealizationStage& r = scene_->realization();
    const int cf = surfaces_.cover_face(surface, face);
    if (cf < 0) return std::nullopt;
    const glm::mat4 m = model(surface);
    std::array<glm::vec3, 3> out;
    for (int c = 0; c < 3; ++c) out[c] = glm::vec3(m * glm::vec4(to_glm(r.positions()[r.cover->cover.mesh.triangle(cf)[c]]), 1.0f));
    return out;
  }
  if (surface < 0 || surface > scene_->params().N || face < 0 || face >= base().num_faces()) return std::nullopt;
  const glm::mat4 m = model(surface);
  std::array<glm::vec3, 3> out;
  for (int c = 0; c < 3; ++c) out[c] = glm::vec3(m * glm::vec4(to_glm(base().position(base().triangle(face)[c])), 1.0f));
  return out;
}

std::optional<CoverPart> SceneView::part_at(int surface, int face) const {
  return cover_face_part(scene_->realization(), surfaces_.cover_face(surface, face));
}

glm::vec3 SceneView::cover_face_world(int cf) const {
  const RealizationStage& r = scene_->realization();
  const BranchedCover& c = r.cover->cover;
  if (cf < 0 || cf >= c.mesh.num_faces()) return glm::vec3(0.0f);
  if (!realized()) {  // layer l drawn by its matrix, faces l * F .. (l + 1) * F - 1
    const auto tri = world_triangle(1 + cf / c.base_faces, cf % c.base_faces);
    return tri ? ((*tri)[0] + (*tri)[1] + (*tri)[2]) / 3.0f : glm::vec3(0.0f);
  }
  glm::vec3 sum(0.0f);
  for (int v : c.mesh.triangle(cf)) sum += to_glm(r.positions()[v]);
  return glm::vec3(realization_model() * glm::vec4(sum / 3.0f, 1.0f));
}

std::optional<glm::vec3> SceneView::station_world(int c) const {
  const std::vector<LayerTransform>& st = scene_->realization().layout.stations;
  if (!scene_->realization().tubes || c < 0 || c >= static_cast<int>(st.size())) return std::nullopt;
  const auto& t = st[c].translate;
  return glm::vec3(realization_model() * glm::vec4(float(t[0]), float(t[1]), float(t[2]), 1.0f));
}

glm::vec3 SceneView::base_vertex_world(int v) const {
  return glm::vec3(model(0) * glm::vec4(to_glm(base().position(v)), 1.0f));
}

int SceneView::nearest_vertex(int f, const glm::vec3& world) const {
  const auto tri = world_triangle(0, f);
  if (!tri) return -1;
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (glm::length((*tri)[c] - world) < glm::length((*tri)[best] - world)) best = c;
  return base().triangle(f)[best];
}

std::optional<Fiber> SceneView::fiber_at(int surface, int face, const glm::vec3& world) const {
  const VerifiedCover& vc = drawn_cover();
  std::optional<std::array<glm::vec3, 3>> tri;
  if (surface == 0 && realized()) {  // the drawn base: the realization's cover's (for tubes the refined one)
    if (face < 0 || face >= vc.safe.mesh.num_faces()) return std::nullopt;
    tri.emplace();
    for (int c = 0; c < 3; ++c)
      (*tri)[c] = glm::vec3(model(0) * glm::vec4(to_glm(vc.safe.mesh.position(vc.safe.mesh.triangle(face)[c])), 1.0f));
  } else {
    tri = world_triangle(surface, face);
  }
  if (!tri) return std::nullopt;
  const std::array<double, 3> bary = barycentric(*tri, world);
  if (surface > 0 && realized()) {  // drawn (surface, face) -> the realization's cover face (stations are a surface of their own)
    const int cf = surfaces_.cover_face(surface, face);
    if (cf < 0) return std::nullopt;
    return realized_fiber_at(vc, vc.cover.layer(cf), vc.cover.base_face(cf), bary);
  }
  return bcs::fiber_at(vc, surface - 1, face, bary);
}

void SceneView::tool_click(int face, const glm::vec3& world) {
  if (tool_ == SceneTool::edit_cut) {
    const int e = nearest_edge(base(), face, barycentric(*world_triangle(0, face), world));
    jobs_.run([&](Scene& s) { s.edit_cut_graph_at(face, e); });
    return;
  }
  const int v = nearest_vertex(face, world);
  if (!picks_.pending) {
    picks_.pending = v;
    return;
  }
  const int a = *std::exchange(picks_.pending, std::nullopt);
  const SceneTool t = tool_;
  jobs_.run([&](Scene& s) {
    const int ka = k_at(s.params().singularities, a);
    switch (t) {
      case SceneTool::place_pair: s.add_pair(a, v); break;
      case SceneTool::remove_pair: s.remove_pair(a, v); break;
      case SceneTool::merge: s.merge_singularities(a, v); break;
      case SceneTool::split: s.split_singularity(a, ka > 0 ? 1 : -1, v); break;
      default: break;
    }
  });
}

bool SceneView::realized() const {
  const RealizationStage& r = scene_->realization();
  return r.mode == RealizationMode::laplacian || r.mode == RealizationMode::tubes || r.deformation || r.inflation;
}

bool SceneView::on_pick(int surface, int face, const glm::vec3& world) {
  if (drag_.active() || part_drag_.active()) return true;
  if (surface > 0 && realized() && scene_->params().animation.kind != InflationKind::none) {
    // With an animation, a click on the realized cover chooses what to inflate (faces of
    // realization().cover); without one it pins the fiber, as on any layer.
    const int cf = surfaces_.cover_face(surface, face);
    if (cf < 0) return false;
    jobs_.run([&](Scene& s) { s.set_animation_target_at(cf); });
    return true;
  }
  if (!world_triangle(surface, face)) return false;
  if ((two_click_tool(tool_) || tool_ == SceneTool::edit_cut) && surface == 0) {
    tool_click(face, world);
    return true;
  }
  picks_.fiber = fiber_at(surface, face, world);
  return false;
}

bool SceneView::pin_base_fiber(int vertex, int face) {
  if (vertex >= 0) {
    if (vertex >= base().num_vertices()) return false;
    picks_.fiber = vertex_fiber(drawn_cover(), vertex);
    return true;
  }
  const auto tri = world_triangle(0, face);
  if (!tri) return false;
  picks_.fiber = fiber_at(0, face, ((*tri)[0] + (*tri)[1] + (*tri)[2]) / 3.0f);
  return picks_.fiber.has_value();
}

bool SceneView::on_hover(int vertex, int surface, int face, const glm::vec3& world, int cover_vertex) {
  const std::optional<Hover> before = picks_.hover;
  const bool had_fiber = picks_.hover_fiber.has_value();
  picks_.clear_hover();
  const VerifiedCover& vc = scene_->cover();
  if (surface > 0 && realized()) {  // the realized cover's ids are the realization's cover's (tubes): its parts
    if (const std::optional<CoverPart> p = part_at(surface, face)) picks_.hover = part_hover(*p, surface, tool_);
    if (tool_ == SceneTool::fibers && !picks_.fiber) picks_.hover_fiber = fiber_at(surface, face, world);
  } else if (cover_vertex >= 0) {
    picks_.hover = ramification_hover(drawn_cover().report, cover_vertex);
  } else if (vertex >= 0 && vertex < base().num_vertices()) {
    picks_.hover = singularity_hover(vc, vertex);
  } else if (const auto tri = world_triangle(surface, face)) {
    const EdgeHoverRules rules{overlay.essential, overlay.cut_graph, tool_ == SceneTool::edit_cut, construction_.step >= 0};
    picks_.hover = point_hover(vc, surface, face, barycentric(*tri, world), rules);
    if (tool_ == SceneTool::fibers && !picks_.fiber) picks_.hover_fiber = fiber_at(surface, face, world);
  }
  return !same_hover(before, picks_.hover) || had_fiber || picks_.hover_fiber.has_value();
}

std::string SceneView::hover_text() const {
  return picks_.hover ? web::hover_text(*picks_.hover, base(), scene_->params().N) : "";
}

std::vector<std::pair<int, glm::vec3>> SceneView::singularity_positions() const {
  std::vector<std::pair<int, glm::vec3>> out;
  const glm::mat4 m = model(0);
  for (const auto& s : scene_->field().analysis.singularities)
    out.push_back({s.vertex, glm::vec3(m * glm::vec4(to_glm(base().position(s.vertex)), 1.0f))});
  return out;
}

std::vector<SceneView::RamificationGlyph> SceneView::ramification_glyphs() const {
  std::vector<RamificationGlyph> out;
  const VerifiedCover& vc = drawn_cover();  // on a realization, where it puts each lift
  const std::vector<Vec3>& x = drawn_positions();
  for (const auto& r : vc.cover.ramification) {
    if (r.preimages == vc.cover.N) continue;
    for (const FiberPoint& p : vertex_lifts(vc.cover, vc.safe.mesh, r.base_vertex))
      out.push_back({p.cover_vertex, p.layer, r.k, to_glm(x[p.cover_vertex])});
  }
  return out;
}

std::vector<std::pair<int, glm::vec3>> SceneView::ramification_positions() const {
  std::vector<std::pair<int, glm::vec3>> out;
  // Hidden glyphs catch no hover or click.
  if (!overlay.glyphs || construction_.step >= 0 || layout_.arrangement == Arrangement::base_only) return out;
  const BoundingSphere b = base_bounds();
  const int N = scene_->params().N;
  for (const auto& g : ramification_glyphs())
    out.push_back({g.cover_vertex, glm::vec3(layout_.model(1 + g.layer, b, N) * glm::vec4(g.local, 1.0f))});
  return out;
}

glm::vec3 SceneView::fiber_point_world(const Fiber& fiber, const FiberPoint& p) const {
  return glm::vec3(model(p.layer + 1) * glm::vec4(fiber_point_position(drawn_cover(), drawn_positions(), fiber, p), 1.0f));
}

TriangleSoup SceneView::cover_soup(CoverPositions positions) const { return scene_cover_soup(*scene_, positions); }

}  // namespace bcs::web
