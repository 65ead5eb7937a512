#include "core/common/stopwatch.h"
#include "core/scene/scene.h"

#include <chrono>
#include <queue>
#include <span>

#include "core/common/error.h"
#include "core/cover/cover_memory.h"
#include "core/field/designed_field.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/require_closed_manifold.h"

namespace bcs {

namespace {

bool same_mesh(const MeshSource& a, const MeshSource& b) {
  return a.kind == b.kind && a.name == b.name && (a.kind != "primitive" || a.faces == b.faces) &&
         (a.kind != "file" || a.data == b.data || (a.data && b.data && *a.data == *b.data));
}

MeshFormat format_of(const std::string& name) { return mesh_format_from_path(name); }

std::shared_ptr<MeshStage> load_mesh_stage(const MeshSource& src, const std::string* sample_bytes) {
  auto st = std::make_shared<MeshStage>();
  if (src.kind == "primitive") {
    st->soup = make_primitive(src.name, src.faces);
  } else {
    const std::string* bytes = src.data ? src.data.get() : sample_bytes;
    if (!bytes) throw Error("the sample mesh \"" + src.name + "\" was not provided to the scene");
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes->data());
    LoadOptions load;  // glTF is welded by the reader itself
    st->soup = read_mesh_from_memory(std::span<const std::uint8_t>(p, bytes->size()), format_of(src.name), src.name, load);
  }
  st->base = require_closed_manifold(st->soup);
  st->generators = homology_generators(st->base).dual_loops;
  st->solver = std::make_unique<PrescribedFieldSolver>(st->base, st->generators);
  return st;
}

std::shared_ptr<FieldStage> make_field_stage(const MeshStage& m, const SceneParams& p) {
  auto st = std::make_shared<FieldStage>();
  if (p.field_mode == "smoothest") {
    const FaceFrames& fr = m.solver->frames();
    st->field = smoothest_field(m.base, fr, m.solver->transport(), p.N);
    st->mesh = m.base;
    st->generators = m.generators;
  } else {
    std::vector<std::optional<int>> hol = p.holonomy;
    hol.resize(m.generators.size());
    DesignedField d = design_field(m.base, m.generators, *m.solver, p.N, p.singularities, hol);
    st->mesh = std::move(d.mesh);
    st->generators = std::move(d.generators);
    st->field = std::move(d.field);
    st->faces_added = d.faces_added;
    st->analysis = std::move(d.analysis);
    return st;
  }
  st->analysis = analyze_field(st->mesh, m.solver->transport(), m.solver->angle_defects(), st->field, st->generators);
  return st;
}

// Two vertices far apart (graph distance) for the default +- pair.
std::pair<int, int> far_pair(const SurfaceMesh& m) {
  std::vector<int> dist(m.num_vertices(), -1);
  std::queue<int> q;
  q.push(0);
  dist[0] = 0;
  int last = 0;
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    last = v;
    for (int h : m.outgoing_halfedges(v))
      if (dist[m.head(h)] < 0) dist[m.head(h)] = dist[v] + 1, q.push(m.head(h));
  }
  return {0, last};
}

}  // namespace

SceneParams default_scene_params() {
  SceneParams p;
  p.mesh = {"primitive", "torus", 1200, nullptr};
  p.N = 2;
  const SurfaceMesh torus = SurfaceMesh::from_soup(make_primitive("torus", 1200));
  const auto [a, b] = far_pair(torus);
  p.singularities = normalized({{a, 1}, {b, -1}});
  return p;
}

CoverStage build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k, int seed,
                                std::int64_t memory_limit_mb, const std::vector<CutGraphEdit>& cut_edits) {
  CoverStage st;
  const auto ts = std::chrono::steady_clock::now();
  st.safe = split_singular_edges(base, field, k);
  check_cover_memory(field.N, st.safe.mesh.num_faces(), memory_limit_mb);
  const FaceFrames fr = face_frames(st.safe.mesh);
  const EdgeMatching mt = principal_matching(st.safe.mesh, edge_transport(st.safe.mesh, fr), st.safe.field);
  st.safe_ms = ms_since(ts);
  const auto t0 = std::chrono::steady_clock::now();
  st.cut = grow_cut_graph(st.safe.mesh, mt, st.safe.k, seed);
  for (size_t i = 0; i < cut_edits.size(); ++i) {
    try {
      st.cut = apply_cut_graph_edit(st.safe.mesh, st.cut, st.safe.k, cut_edits[i]);
    } catch (const CoverError& e) {
      throw CoverError("cut-graph edit " + std::to_string(i + 1) + " of " + std::to_string(cut_edits.size()) +
                       " does not fit this scene: " + e.what());
    }
  }
  st.cover = build_cover(st.safe.mesh, st.cut, st.safe.k);
  st.build_ms = ms_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  st.report = verify_cover(st.safe.mesh, st.safe.field, st.cover);
  st.verify_ms = ms_since(t1);
  return st;
}

Scene::Scene(SceneParams params, const std::string* sample_bytes) { commit(std::move(params), sample_bytes, false); }

void Scene::commit(SceneParams next, const std::string* sample_bytes, bool record_undo) {
  check_rosy_n(next.N);
  if (next.field_mode != "prescribed" && next.field_mode != "smoothest")
    throw Error("field mode must be prescribed or smoothest");
  if (next.mesh.kind == "sample" && !next.mesh.data && sample_bytes)
    next.mesh.data = std::make_shared<const std::string>(*sample_bytes);  // kept for undo, not serialised
  std::shared_ptr<MeshStage> mesh = mesh_;
  const bool mesh_changed = !mesh || !same_mesh(next.mesh, params_.mesh);
  if (mesh_changed) mesh = load_mesh_stage(next.mesh, sample_bytes);
  const bool field_changed = mesh_changed || next.N != params_.N || next.field_mode != params_.field_mode ||
                             next.singularities != params_.singularities || next.holonomy != params_.holonomy;
  std::shared_ptr<FieldStage> field = field_;
  if (field_changed) field = make_field_stage(*mesh, next);
  std::shared_ptr<CoverStage> cover = cover_;
  const bool cut_changed = next.cut_edits != params_.cut_edits;
  if (field_changed || next.seed_face != params_.seed_face || cut_changed || !cover) {
    const long long faces = static_cast<long long>(next.N) * field->mesh.num_faces();
    if (faces > kMaxSceneCoverFaces)
      throw CoverError("the " + std::to_string(next.N) + "-fold cover would have " + std::to_string(faces) +
                       " triangles (the app builds up to " + std::to_string(kMaxSceneCoverFaces) +
                       "): lower N or use a coarser mesh; bcs cover builds larger ones");
    cover = std::make_shared<CoverStage>(
        build_verified_cover(field->mesh, field->field, field->analysis.k,
                             next.seed_face < field->mesh.num_faces() ? next.seed_face : -1,  // stale after refining
                             /*memory_limit_mb=*/1536, next.cut_edits));
    // Paper property 7: editing the cut graph cannot change the cover's topology.
    if (cover_ && !field_changed && next.seed_face == params_.seed_face && cut_changed &&
        !(topology_of(cover->report) == topology_of(cover_->report)))
      throw InternalError("a cut-graph edit changed the cover's topology (chi " + std::to_string(cover_->report.chi_cover) +
                          " -> " + std::to_string(cover->report.chi_cover) + "): this is a bug");
  }
  // Everything computed: now change the scene (nothing below throws).
  if (record_undo) {
    undo_.push_back(params_);
    redo_.clear();
  }
  params_ = std::move(next);
  mesh_ = std::move(mesh);
  field_ = std::move(field);
  cover_ = std::move(cover);
  ++revision_;
  if (mesh_changed) ++mesh_revision_;
  if (field_changed) ++field_revision_;
}

void Scene::apply(SceneParams next, const std::string* sample_bytes) { commit(std::move(next), sample_bytes, true); }

void Scene::edit(const std::function<void(SceneParams&)>& change) {
  SceneParams next = params_;
  change(next);
  // Cut edits name edges of the cover's base and act on the grown cut graph: a new field or
  // seed leaves them stale, unless the change set new ones itself.
  const bool stale = !same_mesh(next.mesh, params_.mesh) || next.N != params_.N || next.field_mode != params_.field_mode ||
                     next.singularities != params_.singularities || next.holonomy != params_.holonomy ||
                     next.seed_face != params_.seed_face;
  if (stale && next.cut_edits == params_.cut_edits) next.cut_edits.clear();
  commit(std::move(next), nullptr, true);
}

void Scene::set_n(int N, std::string* what_changed) {
  check_rosy_n(N);
  edit([&](SceneParams& p) {
    if (p.field_mode == "prescribed")
      p.singularities = rescale_for_n(p.singularities, p.N, N, mesh_->base.euler_characteristic(), 0, what_changed);
    p.holonomy.clear();
    p.N = N;
  });
}

void Scene::set_field_mode(const std::string& mode) {
  edit([&](SceneParams& p) {
    if (mode == "prescribed" && p.field_mode != "prescribed") {
      // Continue from what the smoothest field has (its singularities, on the base mesh).
      p.singularities = field_->analysis.singularities;
      p.holonomy.assign(field_->analysis.holonomy.begin(), field_->analysis.holonomy.end());
    }
    p.field_mode = mode;
  });
}

void Scene::add_pair(int plus, int minus) {
  edit([&](SceneParams& p) { p.field_mode = "prescribed"; p.singularities = bcs::add_pair(p.singularities, plus, minus); });
}
void Scene::move_singularity(int from, int to) {
  edit([&](SceneParams& p) { p.singularities = bcs::move_singularity(p.singularities, from, to); });
}
void Scene::remove_pair(int a, int b) {
  edit([&](SceneParams& p) { p.singularities = bcs::remove_pair(p.singularities, a, b); });
}
void Scene::merge_singularities(int a, int b) {
  edit([&](SceneParams& p) { p.singularities = bcs::merge_singularities(p.singularities, a, b); });
}
void Scene::split_singularity(int v, int part, int to) {
  edit([&](SceneParams& p) { p.singularities = bcs::split_singularity(p.singularities, v, part, to); });
}
void Scene::set_holonomy(int generator, std::optional<int> k) {
  const int ng = static_cast<int>(mesh_->generators.size());
  if (generator < 0 || generator >= ng)
    throw FieldError("generator " + std::to_string(generator) + " does not exist (this surface has " + std::to_string(ng) + ")");
  edit([&](SceneParams& p) {
    p.holonomy.resize(ng);
    p.holonomy[generator] = k;
  });
}
void Scene::set_seed_face(int face) {
  if (face < -1 || face >= field_->mesh.num_faces()) throw CoverError("seed face " + std::to_string(face) + " does not exist");
  edit([&](SceneParams& p) { p.seed_face = face; });
}

void Scene::edit_cut_graph(const CutGraphEdit& e) {
  edit([&](SceneParams& p) { p.cut_edits.push_back(e); });
}
void Scene::edit_cut_graph_at(int face, int edge) {
  edit_cut_graph(cut_graph_edit_at(cover_->safe.mesh, cover_->cut, face, edge));
}
void Scene::clear_cut_edits() {
  edit([](SceneParams& p) { p.cut_edits.clear(); });
}

bool Scene::undo() {
  if (undo_.empty()) return false;
  SceneParams prev = undo_.back();
  SceneParams cur = params_;
  commit(std::move(prev), nullptr, false);
  undo_.pop_back();
  redo_.push_back(std::move(cur));
  return true;
}

bool Scene::redo() {
  if (redo_.empty()) return false;
  SceneParams next = redo_.back();
  SceneParams cur = params_;
  commit(std::move(next), nullptr, false);
  redo_.pop_back();
  undo_.push_back(std::move(cur));
  return true;
}

}  // namespace bcs
