// SceneView: the scene's state for the bridge, layout, GPU buffers, heavy-edit jobs, drags.
#include "web/scene/scene_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numeric>
#include <set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/cover/cover_layout.h"
#include "core/cover/edit_cut_graph.h"
#include "core/field/rosy_field.h"
#include "core/mesh/geometry.h"
#include "web/render/palette.h"
#include "web/scene/scene_view_detail.h"

namespace bcs::web {

using nlohmann::json;
using namespace scene_detail;
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace


const char* tool_name(SceneTool t) {
  switch (t) {
    case SceneTool::fibers: return "fibers";
    case SceneTool::place_pair: return "placePair";
    case SceneTool::remove_pair: return "removePair";
    case SceneTool::merge: return "merge";
    case SceneTool::split: return "split";
    case SceneTool::edit_cut: return "editCut";
  }
  return "fibers";
}

std::optional<SceneTool> tool_from_name(const std::string& name) {
  for (SceneTool t : {SceneTool::fibers, SceneTool::place_pair, SceneTool::remove_pair, SceneTool::merge, SceneTool::split,
                      SceneTool::edit_cut})
    if (name == tool_name(t)) return t;
  return std::nullopt;
}

SceneView::SceneView(Reporter report_error) : report_(std::move(report_error)), scene_(std::make_unique<Scene>()) {}

bool SceneView::run(const std::function<void(Scene&)>& edit, bool report) {
  cancel_job();
  const auto t0 = Clock::now();
  try {
    edit(*scene_);
    error_.clear();
    edit_ms_ = ms_since(t0);
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    if (report && report_) report_(error_);
    return false;
  }
}

void SceneView::set_tool(SceneTool t) {
  tool = t;
  pending_.reset();
  if (t == SceneTool::edit_cut) show_essential = true;
}

bool SceneView::start(const std::function<void(Scene&)>& edit, std::function<void()> on_done) {
  cancel_job();
  try {
    job_ = scene_->make_job(edit);
  } catch (const std::exception& e) {
    error_ = e.what();
    last_job_ = {false, error_, {}};
    if (report_) report_(error_);
    return false;
  }
  error_.clear();
  job_figures_ = {};
  on_done_ = std::move(on_done);
  if (!job_) {  // nothing to compute
    last_job_ = {};
    if (on_done_) std::exchange(on_done_, nullptr)();
  }
  return true;
}

double SceneView::JobFigures::total_ms() const {
  double t = 0;
  for (const auto& s : step_ms) t += s.second;
  return t;
}

double SceneView::JobFigures::longest_step_ms() const {
  double t = 0;
  for (const auto& s : step_ms) t = std::max(t, s.second);
  return t;
}

void SceneView::advance() {
  // Steps run while the frame has spent under this much on them; one step is never split.
  constexpr double kFrameBudgetMs = 8;
  if (!job_) return;
  const auto t0 = Clock::now();
  try {
    do {
      const auto ts = Clock::now();
      std::string stage = job_->step_name();
      job_->step();
      const double ms = ms_since(ts);
      job_figures_.step_ms.emplace_back(std::move(stage), ms);
    } while (!job_->done() && ms_since(t0) < kFrameBudgetMs);
    if (!job_->done()) return;
    scene_->finish(*job_);
    job_.reset();
    edit_ms_ = job_figures_.total_ms();
    last_job_ = job_figures_;
    if (on_done_) std::exchange(on_done_, nullptr)();
  } catch (const std::exception& e) {
    job_.reset();
    on_done_ = nullptr;
    error_ = e.what();
    last_job_ = job_figures_;
    last_job_.ok = false;
    last_job_.error = error_;
    if (report_) report_(error_);
  }
}

void SceneView::commit_layout() {
  const Layout l = layout;
  run([&](Scene& s) {
    s.edit([&](SceneParams& p) {
      p.realization = l.realization;
      p.explode = l.explode;
      p.layer_transforms = l.transforms;
    });
  });
}

void SceneView::sync_gpu() {
  if (scene_->revision() != layout_revision_) {
    const SceneParams& p = scene_->params();
    layout = {p.realization, p.explode, p.layer_transforms};
    layout_revision_ = scene_->revision();
  }
  if (uploaded_revision_ == scene_->revision() && base_gpu_) return;
  // Layout-only revisions keep the buffers: compare what the buffers were built from.
  const VerifiedCover* now = &scene_->cover();
  uploaded_revision_ = scene_->revision();
  if (built_from_ == now && base_gpu_) return;
  built_from_ = now;
  const auto t0 = Clock::now();
  const BranchedCover& c = now->cover;
  base_gpu_ = std::make_unique<GpuMesh>(base());
  const std::vector<Vec3> normals = vertex_normals(c.mesh);
  layer_gpu_.clear();
  for (int l = 0; l < c.N; ++l) layer_gpu_.push_back(std::make_unique<GpuMesh>(c.mesh, normals, l * c.base_faces, c.base_faces));
  frames_ = face_frames(base());
  ++gpu_generation_;
  fiber_.reset();
  clear_hover();
  pending_.reset();
  step = std::min(step, num_steps() - 1);
  glFinish();  // the upload is part of the measured edit
  upload_ms_ = ms_since(t0);
}

void SceneView::show_lic_fields(LicView& lic) {
  if (!base_gpu_ || lic_generation_ == gpu_generation_) return;
  lic_generation_ = gpu_generation_;
  lic.clear_fields();
  const VerifiedCover& st = scene_->cover();
  const BranchedCover& c = st.cover;
  lic.show_field(base_gpu_.get(), base(), rosy_vectors(frames_, st.safe.field), c.N);
  for (int l = 0; l < c.N && l < static_cast<int>(layer_gpu_.size()); ++l) {
    // Layer l alone (its faces, the cover's vertex ids), with the lifted vector field.
    std::vector<std::array<int, 3>> tris(c.mesh.triangles().begin() + l * c.base_faces,
                                         c.mesh.triangles().begin() + (l + 1) * c.base_faces);
    std::vector<Vec3> vectors(c.base_faces);
    for (int f = 0; f < c.base_faces; ++f) {
      const int cf = c.cover_face(l, f);
      vectors[f] = rosy_direction(frames_, st.safe.field, c.base_face(cf), c.direction(cf));
    }
    const SurfaceMesh layer = SurfaceMesh::from_gluing(c.mesh.positions(), std::move(tris),
                                                       std::vector<int>(3 * c.base_faces, -1));
    lic.show_field(layer_gpu_[l].get(), layer, vectors, 1);
  }
}

void SceneView::ensure_steps() const {
  if (steps_revision_ == scene_->field_revision() * 7919 + scene_->revision()) return;
  steps_revision_ = scene_->field_revision() * 7919 + scene_->revision();
  steps_ = construction_steps(base(), scene_->cover().cut);
  growth_rank_.assign(base().num_faces(), 0);
  for (size_t i = 0; i < steps_.growth_order.size(); ++i) growth_rank_[steps_.growth_order[i]] = static_cast<int>(i);
}

int SceneView::num_steps() const { return 1 + kGrowthChunks + 4 + kStitchChunks; }

std::string SceneView::step_name() const {
  if (step < 0) return "the verified cover";
  if (step == 0) return "seed face";
  if (step <= kGrowthChunks) return "region growing (" + std::to_string(step) + "/" + std::to_string(kGrowthChunks) + ")";
  const int s = step - kGrowthChunks;
  if (s == 1) return "cut graph";
  if (s == 2) return "essential cut graph";
  if (s == 3) return "cut open along the essential cut graph";
  if (s == 4) return "replicate N layers";
  return "stitch across the essential edges (" + std::to_string(s - 4) + "/" + std::to_string(kStitchChunks) + ")";
}

glm::mat4 SceneView::model(int layer_id) const {
  const BoundingSphere b = bounding_sphere(base());
  const float d = 2.0f * b.radius;
  const int N = scene_->params().N;
  const bool side = arrangement == Arrangement::side_by_side;
  // Side by side along the screen's horizontal at the default camera azimuth (camera.h's yaw
  // 0.6): the base on the left, the cover on the right. Fixed in the world, so orbiting
  // does not move them.
  const glm::vec3 across = side ? 0.65f * d * glm::vec3(-std::sin(0.6f), std::cos(0.6f), 0.0f) : glm::vec3(0.0f);
  if (layer_id == 0) return glm::translate(glm::mat4(1.0f), -across);
  const int l = layer_id - 1;
  const float spread = static_cast<float>((layout.realization == RealizationMode::stacked ? 1.0 : 0.0) + layout.explode);
  const glm::vec3 offset = across + glm::vec3(0, 0, (l - 0.5f * (N - 1)) * 0.75f * d * spread);
  glm::mat4 m = glm::translate(glm::mat4(1.0f), offset + b.centre);
  if (l < static_cast<int>(layout.transforms.size())) {
    const LayerTransform& t = layout.transforms[l];
    m = glm::translate(m, glm::vec3(t.translate[0], t.translate[1], t.translate[2]));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[2])), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[1])), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[0])), glm::vec3(1, 0, 0));
    m = glm::scale(m, glm::vec3(float(t.scale)));
  }
  return glm::translate(m, -b.centre);
}

std::vector<SurfaceLayer> SceneView::layers(bool translucent, float opacity, int picked_layer, int picked_face) const {
  std::vector<SurfaceLayer> out;
  if (!base_gpu_) return out;
  const bool cover_built = step < 0 || step > kGrowthChunks + 3;
  const bool show_base = arrangement != Arrangement::cover_only || !cover_built;
  const bool show_cover = arrangement != Arrangement::base_only && cover_built;
  auto add = [&](const GpuMesh* mesh, int id, glm::vec3 colour) {
    SurfaceLayer l;
    l.mesh = mesh;
    l.id = id;
    l.model = model(id);
    l.colour = colour;
    l.opacity = translucent ? opacity : 1.0f;
    out.push_back(l);
  };
  if (show_base) add(base_gpu_.get(), 0, glm::vec3(0.80f, 0.81f, 0.84f));
  if (show_cover)
    for (size_t l = 0; l < layer_gpu_.size(); ++l) add(layer_gpu_[l].get(), 1 + int(l), layer_colour(int(l)));
  return out;
}

BoundingSphere SceneView::bounds() const {
  const BoundingSphere b = bounding_sphere(base());
  std::vector<int> ids{0};
  for (int l = 0; l < scene_->params().N; ++l) ids.push_back(1 + l);
  glm::vec3 lo(1e30f), hi(-1e30f);
  float scale = 1;
  for (int id : ids) {
    const glm::mat4 m = model(id);
    const glm::vec3 c = glm::vec3(m * glm::vec4(b.centre, 1.0f));
    const float s = glm::length(glm::vec3(m[0]));
    scale = std::max(scale, s);
    lo = glm::min(lo, c - glm::vec3(b.radius * s));
    hi = glm::max(hi, c + glm::vec3(b.radius * s));
  }
  return {0.5f * (lo + hi), 0.5f * glm::length(hi - lo)};
}

std::optional<std::array<glm::vec3, 3>> SceneView::world_triangle(int layer_id, int face) const {
  if (layer_id < 0 || layer_id > scene_->params().N || face < 0 || face >= base().num_faces()) return std::nullopt;
  const glm::mat4 m = model(layer_id);
  std::array<glm::vec3, 3> out;
  for (int c = 0; c < 3; ++c) out[c] = glm::vec3(m * glm::vec4(gl(base().position(base().triangle(face)[c])), 1.0f));
  return out;
}

glm::vec3 SceneView::base_position(int v) const { return gl(base().position(v)); }

int SceneView::nearest_vertex(int f, const glm::vec3& world) const {
  const auto tri = world_triangle(0, f);
  if (!tri) return -1;
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (glm::length((*tri)[c] - world) < glm::length((*tri)[best] - world)) best = c;
  return base().triangle(f)[best];
}

std::vector<std::pair<int, glm::vec3>> SceneView::singularity_positions() const {
  std::vector<std::pair<int, glm::vec3>> out;
  const glm::mat4 m = model(0);
  for (const auto& s : scene_->field().analysis.singularities)
    out.push_back({s.vertex, glm::vec3(m * glm::vec4(base_position(s.vertex), 1.0f))});
  return out;
}

void SceneView::begin_drag(int vertex) {
  drag_from_ = drag_to_ = drag_at_ = vertex;
  drag_live_ = true;
  drag_revision_ = scene_->revision();
  scene_->begin_gesture();
}

bool SceneView::update_drag() {
  if (!dragging() || !drag_live_ || drag_to_ < 0 || drag_to_ == drag_at_) return false;
  const int from = drag_at_, to = drag_to_;
  const auto t0 = Clock::now();
  // A refused target (another singularity there) leaves it where it is, silently: the
  // pointer moves on. Only the release reports.
  if (!run([&](Scene& s) { s.move_singularity(from, to); }, false)) return false;
  drag_at_ = to;
  sync_gpu();
  if (ms_since(t0) > kLiveDragMs) drag_live_ = false;
  return true;
}

std::vector<SceneView::RamificationGlyph> SceneView::ramification_glyphs() const {
  std::vector<RamificationGlyph> out;
  const BranchedCover& c = scene_->cover().cover;
  for (const auto& r : c.ramification) {
    if (r.preimages == c.N) continue;
    Fiber lifts;
    add_fiber_points_for_vertex(lifts, r.base_vertex);
    for (const auto& p : lifts.points) out.push_back({p.cover_vertex, p.layer, r.k, p.local});
  }
  return out;
}

std::vector<std::pair<int, glm::vec3>> SceneView::ramification_positions() const {
  std::vector<std::pair<int, glm::vec3>> out;
  if (step >= 0 || arrangement == Arrangement::base_only) return out;
  for (const auto& g : ramification_glyphs())
    out.push_back({g.cover_vertex, glm::vec3(model(1 + g.layer) * glm::vec4(g.local, 1.0f))});
  return out;
}

bool SceneView::end_drag() {
  const int from = drag_from_, at = drag_at_, to = drag_to_;
  drag_from_ = drag_to_ = drag_at_ = -1;
  if (from < 0) return false;
  if (to >= 0 && to != at) run([&](Scene& s) { s.move_singularity(at, to); });
  scene_->end_gesture();
  return scene_->revision() != drag_revision_;
}

json SceneView::state() const {
  const Scene& s = *scene_;
  const VerifiedCover& cs = s.cover();
  const CoverReport& r = cs.report;
  const SurfaceMesh& b = base();
  json sing = json::array();
  for (const auto& x : s.field().analysis.singularities)
    sing.push_back({{"vertex", x.vertex}, {"k", x.k}, {"index", double(x.k) / s.params().N}});
  bool preimages = true;
  for (const auto& rc : r.ramification) preimages = preimages && rc.preimages == rc.expected_preimages;
  json fiber = nullptr;
  if (fiber_) {
    json pts = json::array();
    for (const auto& p : fiber_->points) {
      const glm::vec3 w = glm::vec3(model(p.layer + 1 > 0 ? p.layer + 1 : 0) * glm::vec4(p.local, 1.0f));
      pts.push_back({{"layer", p.layer}, {"face", p.face}, {"coverVertex", p.cover_vertex},
                     {"direction", p.direction}, {"world", {w.x, w.y, w.z}}});
    }
    fiber = {{"from", fiber_->from}, {"baseFace", fiber_->base_face}, {"baseVertex", fiber_->base_vertex},
             {"k", fiber_->k}, {"bary", {fiber_->bary.x, fiber_->bary.y, fiber_->bary.z}}, {"points", pts},
             {"count", fiber_->from == "base" ? int(fiber_->points.size()) : 1}};
  }
  json hol = s.field().analysis.holonomy;
  const SceneParams& p = s.params();
  // Per singular vertex of the cover base: its lifts, ramification index, the lifted index
  // measured at each lift, and each lift's cone angle summed from the cover's own corners.
  json ramification = json::array();
  const SurfaceMesh& cm = cs.cover.mesh;
  for (const auto& rc : r.ramification) {
    json cones = json::array();
    for (int cv : rc.cover_vertices) {
      double a = 0;
      for (int h : cm.outgoing_halfedges(cv)) a += corner_angle(cm, h);
      cones.push_back(a);
    }
    ramification.push_back({{"vertex", rc.base_vertex}, {"k", rc.k}, {"preimages", rc.preimages}, {"e", rc.e},
                            {"coverVertices", rc.cover_vertices}, {"lifted", rc.lifted_index},
                            {"expectedLifted", rc.expected_lifted_index}, {"coneAngle", cones},
                            {"baseAngle", 2 * M_PI - angle_defect(b, rc.base_vertex)}});
  }
  return {
      {"visible", visible_},
      {"revision", s.revision()},
      {"mesh", {{"kind", enum_name(kMeshSourceKindNames, p.mesh.kind)}, {"name", p.mesh.name}, {"faces", p.mesh.faces}}},
      {"N", p.N},
      {"fieldMode", enum_name(kFieldModeNames, p.field_mode)},
      {"base", {{"V", b.num_vertices()}, {"E", b.num_edges()}, {"F", b.num_faces()}, {"chi", b.euler_characteristic()}}},
      {"baseAsRead",
       {{"V", s.input_mesh().num_vertices()}, {"E", s.input_mesh().num_edges()}, {"F", s.input_mesh().num_faces()},
        {"chi", s.input_mesh().euler_characteristic()}}},
      {"cover",
       {{"V", r.vertices}, {"E", r.edges}, {"F", r.faces}, {"chi", r.chi_cover}, {"components", r.components},
        {"genus", r.genus ? json(*r.genus) : json(nullptr)}, {"componentsGenus", r.components_genus},
        {"riemannHurwitz", {{"lhs", r.riemann_hurwitz_lhs}, {"rhs", r.riemann_hurwitz_rhs}, {"holds", r.riemann_hurwitz_holds}}},
        {"checks",
         {{"closed", r.closed}, {"manifold", r.manifold}, {"orientable", r.orientable}, {"coveringMap", r.covering_map},
          {"riemannHurwitz", r.riemann_hurwitz_holds}, {"preimages", preimages}, {"liftedIndices", r.lifted_indices}}},
        {"buildMs", cs.build_ms}, {"verifyMs", cs.verify_ms}}},
      {"singularities", sing},
      {"ramification", ramification},
      {"poincareHopf", {{"sumK", s.field().analysis.sum_k}, {"Nchi", (long long)p.N * s.input_mesh().euler_characteristic()},
                        {"holds", s.field().analysis.poincare_hopf}}},
      {"holonomy", hol},
      {"generators", static_cast<int>(s.field().generators.size())},
      {"canUndo", s.can_undo()},
      {"canRedo", s.can_redo()},
      {"layers", enum_name(kRealizationModeNames, p.realization)},
      {"explode", p.explode},
      {"arrangement", arrangement == Arrangement::side_by_side ? "side-by-side"
                      : arrangement == Arrangement::overlaid   ? "overlaid"
                      : arrangement == Arrangement::base_only  ? "base"
                                                               : "cover"},
      {"step", step},
      {"steps", num_steps()},
      {"stepName", step_name()},
      {"fiber", fiber},
      {"pending", pending_ ? json(*pending_) : json(nullptr)},
      {"hover", hover_ ? json{{"kind", hover_->kind}, {"layer", hover_->layer}, {"vertex", hover_->vertex}, {"k", hover_->k},
                              {"coverVertex", hover_->cover_vertex}, {"e", hover_->e}, {"lifted", hover_->lifted},
                              {"edge", hover_->edge}, {"face", hover_->face}, {"gap", hover_->gap}, {"click", hover_->click},
                              {"text", hover_text()}}
                       : json(nullptr)},
      {"hoverFiberCount", hover_fiber_ && hover_fiber_->from == "base" ? int(hover_fiber_->points.size()) : 0},
      {"tool", tool_name(tool)},
      {"overlay", {{"cutGraph", show_cut_graph}, {"essential", show_essential}, {"loops", show_generators},
                   {"glyphs", show_glyphs}, {"directions", show_directions}, {"directionStride", direction_face_stride()}}},
      {"cutEdits", static_cast<int>(p.cut_edits.size())},
      {"essentialEdges", static_cast<int>(essential_cut_graph_edges(cs.cut).size())},
      {"job", job_ ? json{{"stage", job_->step_name()}, {"progress", job_->progress()}, {"steps", job_figures_.step_ms.size()}} : json(nullptr)},
      {"lastJob", {{"ok", last_job_.ok}, {"error", last_job_.error}, {"steps", last_job_.step_ms.size()},
                   {"longestStepMs", last_job_.longest_step_ms()}, {"totalMs", last_job_.total_ms()},
                   {"stepMs", last_job_.step_ms}}},
      {"error", error_},
      {"editMs", edit_ms_},
      {"uploadMs", upload_ms_},
  };
}

TriangleSoup SceneView::cover_soup() const {
  const SurfaceMesh& m = scene_->cover().cover.mesh;
  TriangleSoup s;
  s.positions = m.positions();
  s.triangles = m.triangles();
  s.name = "cover";
  return s;
}

std::vector<std::array<float, 3>> SceneView::cover_face_colours() const {
  const BranchedCover& c = scene_->cover().cover;
  std::vector<std::array<float, 3>> out(c.mesh.num_faces());
  for (int f = 0; f < c.mesh.num_faces(); ++f) {
    const glm::vec3 col = layer_colour(c.layer(f));
    out[f] = {col.x, col.y, col.z};
  }
  return out;
}

}  // namespace bcs::web
