#include "core/scene/scene.h"

#include <queue>

#include "core/common/error.h"
#include "core/mesh/primitives.h"

namespace bcs {

namespace {

bool same_mesh(const MeshSource& a, const MeshSource& b) {
  return a.kind == b.kind && a.name == b.name && a.repairs == b.repairs &&
         (a.kind != MeshSourceKind::primitive || a.faces == b.faces) &&
         (a.kind != MeshSourceKind::file || a.data == b.data || (a.data && b.data && *a.data == *b.data));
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
  p.mesh = {MeshSourceKind::primitive, "torus", 1200, nullptr};
  p.N = 2;
  const SurfaceMesh torus = SurfaceMesh::from_soup(make_primitive("torus", 1200));
  const auto [a, b] = far_pair(torus);
  p.singularities = normalized({{a, 1}, {b, -1}});
  return p;
}

void SceneJob::advance_to_field() {
  step_ = field_changed_ ? Step::field : cover_needed_ ? Step::safe_base : Step::done;
}

void SceneJob::step() {
  switch (step_) {
    case Step::read_mesh:
      mesh_ = read_soup_stage(next_.mesh);
      step_ = Step::validate_mesh;
      break;
    case Step::validate_mesh:
      validate_mesh_stage(*mesh_);
      step_ = Step::generators;
      break;
    case Step::generators:
      generators_mesh_stage(*mesh_);
      step_ = Step::factorise;
      break;
    case Step::factorise:
      if (factorise_mesh_stage(*mesh_, kStepBudgetMs)) advance_to_field();
      break;
    case Step::field:
      if (next_.field_mode == FieldMode::smoothest) {
        smoothest_ = std::make_unique<SmoothestFieldSolver>(mesh_->input, mesh_->solver->transport(), next_.N,
                                                            Factorise::in_steps);
        step_ = Step::smoothest_factorise;
      } else {
        field_ = designed_field_stage(*mesh_, next_);
        step_ = Step::safe_base;
      }
      break;
    case Step::smoothest_factorise:
      if (smoothest_->prepare(kStepBudgetMs)) step_ = Step::smoothest;
      break;
    case Step::smoothest:
      if (smoothest_->iterate()) {
        field_ = smoothest_field_stage(*mesh_, smoothest_->field());
        smoothest_.reset();
        step_ = Step::safe_base;
      }
      break;
    case Step::safe_base: {
      const long long faces = static_cast<long long>(next_.N) * field_->mesh.num_faces();
      if (faces > kMaxSceneCoverFaces)
        throw CoverError("the " + std::to_string(next_.N) + "-fold cover would have " + std::to_string(faces) +
                         " triangles (the app builds up to " + std::to_string(kMaxSceneCoverFaces) +
                         "): lower N or use a coarser mesh; bcs cover builds larger ones");
      build_ = std::make_unique<CoverBuild>();
      cover_safe_base_step(*build_, field_->mesh, field_->field, field_->analysis.k, kSceneCoverMemoryLimitMB);
      step_ = Step::stitch;
      break;
    }
    case Step::stitch:
      // A seed from before a refinement may not exist any more: grow from the automatic one.
      cover_stitch_step(*build_, next_.seed_face < field_->mesh.num_faces() ? next_.seed_face : -1, next_.cut_edits);
      step_ = Step::verify;
      break;
    case Step::verify:
      cover_verify_structure_step(*build_);
      step_ = Step::verify_lifted;
      break;
    case Step::verify_lifted:
      cover_verify_lifted_step(*build_);
      // Paper property 7: editing the cut graph cannot change the cover's topology.
      if (cut_only_ && cover_ && !(topology_of(build_->result.report) == topology_of(cover_->report)))
        throw InternalError("a cut-graph edit changed the cover's topology (chi " + std::to_string(cover_->report.chi_cover) +
                            " -> " + std::to_string(build_->result.report.chi_cover) + "): this is a bug");
      cover_ = std::make_shared<VerifiedCover>(std::move(build_->result));
      build_.reset();
      step_ = Step::done;
      break;
    case Step::done:
      break;
  }
  ++steps_run_;
  if (step_ == Step::done) steps_total_ = steps_run_;
}

namespace {
std::string percent(double progress) { return " (" + std::to_string(static_cast<int>(100 * progress)) + "%)"; }
}  // namespace

std::string SceneJob::step_name() const {
  switch (step_) {
    case Step::read_mesh: return "reading the mesh";
    case Step::validate_mesh: return "checking the mesh: closed, manifold, orientable";
    case Step::generators: return "finding the homology generators";
    case Step::factorise:
      return "factorising the surface's Laplacian" + percent(mesh_->solver ? mesh_->solver->prepare_progress() : 0.0);
    case Step::field: return next_.field_mode == FieldMode::smoothest ? "setting up the connection Laplacian" : "solving for the field";
    case Step::smoothest_factorise: return "factorising the connection Laplacian" + percent(smoothest_->prepare_progress());
    case Step::smoothest:
      return "smoothest field: iteration " + std::to_string(smoothest_->stats().iterations + 1) + " (at most " +
             std::to_string(SmoothestFieldSolver::kMaxIterations) + ")";
    case Step::safe_base: return "splitting singular edges, matching";
    case Step::stitch: return "growing the cut graph, stitching " + std::to_string(next_.N) + " layers";
    case Step::verify: return "verifying the cover: closed, manifold, Riemann-Hurwitz";
    case Step::verify_lifted: return "verifying the cover: lifted indices";
    case Step::done: return "done";
  }
  return "";
}

double SceneJob::progress() const {
  return done() ? 1.0 : std::min(0.99, static_cast<double>(steps_run_) / steps_total_);
}

std::unique_ptr<SceneJob> Scene::prepare(SceneParams next, History history) const {
  check_rosy_n(next.N);
  auto job = std::make_unique<SceneJob>();
  job->history_ = history;
  job->start_revision_ = revision_;
  job->mesh_ = mesh_;
  job->field_ = field_;
  job->cover_ = cover_;
  job->mesh_changed_ = !mesh_ || !same_mesh(next.mesh, params_.mesh);
  job->field_changed_ = job->mesh_changed_ || next.N != params_.N || next.field_mode != params_.field_mode ||
                        next.singularities != params_.singularities || next.holonomy != params_.holonomy;
  const bool cut_changed = next.cut_edits != params_.cut_edits;
  job->cover_needed_ = job->field_changed_ || next.seed_face != params_.seed_face || cut_changed || !cover_;
  job->cut_only_ = !job->field_changed_ && next.seed_face == params_.seed_face && cut_changed;
  job->next_ = std::move(next);
  if (job->mesh_changed_) job->step_ = SceneJob::Step::read_mesh;
  else job->advance_to_field();
  // Steps, estimated for progress(): mesh 3 + factorisation, field 1 (+ factorisation and the
  // most iterations for the smoothest), cover 4; a factorisation counts as 10 steps. A job
  // that runs longer than the estimate shows 99% until it is done.
  const int smoothest = job->next_.field_mode == FieldMode::smoothest ? 10 + SmoothestFieldSolver::kMaxIterations : 0;
  job->steps_total_ = std::max(1, (job->mesh_changed_ ? 13 : 0) + (job->field_changed_ ? 1 + smoothest : 0) +
                                      (job->cover_needed_ ? 4 : 0));
  return job;
}

void Scene::finish(SceneJob& job) {
  while (!job.done()) job.step();
  if (job.start_revision_ != revision_)
    throw Error("the scene changed while this edit was being computed: make the edit again");
  // Everything computed: now change the scene (nothing below throws).
  switch (job.history_) {
    case History::record:
      if (!gesture_) undo_.push_back(params_);  // a gesture records its start when it ends
      redo_.clear();
      break;
    case History::undo:
      redo_.push_back(params_);
      undo_.pop_back();
      break;
    case History::redo:
      undo_.push_back(params_);
      redo_.pop_back();
      break;
    case History::none: break;
  }
  params_ = std::move(job.next_);
  mesh_ = std::move(job.mesh_);
  field_ = std::move(job.field_);
  cover_ = std::move(job.cover_);
  ++revision_;
  if (job.mesh_changed_) ++mesh_revision_;
  if (job.field_changed_) ++field_revision_;
}

void Scene::commit(SceneParams next, History history) {
  std::unique_ptr<SceneJob> job = prepare(std::move(next), history);
  if (!capture_.active) {
    finish(*job);
    return;
  }
  // A second change would be prepared from the parameters before the first: refuse it
  // rather than drop the first.
  if (capture_.job) throw InternalError("a scene job carries one edit, and this one made two: this is a bug");
  capture_.job = std::move(job);
}

std::unique_ptr<SceneJob> Scene::make_job(const std::function<void(Scene&)>& edit) {
  if (capture_.active) throw InternalError("make_job was called from inside an edit: this is a bug");
  capture_.active = true;
  struct EndCapture {
    JobCapture& c;
    ~EndCapture() {
      c.active = false;
      c.job.reset();
    }
  } end{capture_};
  edit(*this);
  return std::move(capture_.job);
}

Scene::Scene(SceneParams params) { commit(std::move(params), History::none); }

void Scene::apply(SceneParams next) { commit(std::move(next), History::record); }

void Scene::edit(const std::function<void(SceneParams&)>& change) {
  SceneParams next = params_;
  change(next);
  // Cut edits name edges of the cover base and act on the grown cut graph: a new field or
  // seed leaves them stale, unless the change set new ones itself.
  const bool stale = !same_mesh(next.mesh, params_.mesh) || next.N != params_.N || next.field_mode != params_.field_mode ||
                     next.singularities != params_.singularities || next.holonomy != params_.holonomy ||
                     next.seed_face != params_.seed_face;
  if (stale && next.cut_edits == params_.cut_edits) next.cut_edits.clear();
  // Singularities changed by anything but a change of N (set_n derives them from the
  // design) are the user's new design.
  if (next.N == params_.N && next.singularities != params_.singularities && next.design == params_.design)
    next.design.reset();
  commit(std::move(next), History::record);
}

void Scene::set_mesh(MeshSource source) {
  SceneParams next = params_;
  next.mesh = std::move(source);
  next.singularities.clear();
  next.design.reset();
  next.holonomy.clear();
  next.field_mode = FieldMode::smoothest;
  next.seed_face = -1;
  next.cut_edits.clear();
  next.layer_transforms.clear();
  commit(std::move(next), History::record);
}

std::string Scene::set_n(int N) {
  check_rosy_n(N);
  std::string what_changed;
  edit([&](SceneParams& p) {
    if (p.field_mode == FieldMode::prescribed) {
      const FieldDesign design = p.design.value_or(FieldDesign{p.N, p.singularities});
      RescaledSingularities r = rescale_for_n(design.singularities, design.N, N, input_mesh().euler_characteristic(), 0);
      p.singularities = std::move(r.singularities);
      what_changed = std::move(r.what_changed);
      if (N == design.N) p.design.reset();
      else p.design = design;
    }
    p.holonomy.clear();
    p.N = N;
  });
  return what_changed;
}

std::string Scene::field_design_note() const {
  const SceneParams& p = params_;
  if (!p.design || p.field_mode != FieldMode::prescribed) return "";
  return rescale_for_n(p.design->singularities, p.design->N, p.N, input_mesh().euler_characteristic(), 0).what_changed;
}

void Scene::set_field_mode(FieldMode mode) {
  edit([&](SceneParams& p) {
    if (mode == FieldMode::prescribed && p.field_mode != FieldMode::prescribed) {
      // Continue from what the smoothest field has (its singularities, on the input mesh):
      // they are the design from now on.
      p.singularities = field_->analysis.singularities;
      p.design.reset();
      p.holonomy.assign(field_->analysis.holonomy.begin(), field_->analysis.holonomy.end());
    }
    p.field_mode = mode;
  });
}

void Scene::add_pair(int plus, int minus) {
  edit([&](SceneParams& p) { p.field_mode = FieldMode::prescribed; p.singularities = bcs::add_pair(p.singularities, plus, minus); });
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
std::string Scene::set_holonomy(int generator, std::optional<int> k) {
  const int ng = static_cast<int>(mesh_->generators.size());
  if (generator < 0 || generator >= ng)
    throw FieldError("generator " + std::to_string(generator) + " does not exist (this surface has " + std::to_string(ng) + ")");
  const bool from_smoothest = params_.field_mode == FieldMode::smoothest;
  edit([&](SceneParams& p) {
    if (from_smoothest) {
      // The smoothest field chooses its own holonomies: continue from it as a design.
      p.field_mode = FieldMode::prescribed;
      p.singularities = field_->analysis.singularities;
      p.design.reset();
      p.holonomy.assign(field_->analysis.holonomy.begin(), field_->analysis.holonomy.end());
    }
    p.holonomy.resize(ng);
    p.holonomy[generator] = k;
  });
  if (!from_smoothest) return "";
  return "switched to the designed field (the smoothest field's singularities and holonomies) to set loop " +
         std::to_string(generator) + "'s holonomy";
}
void Scene::set_seed_face(int face) {
  if (face < -1 || face >= field_->mesh.num_faces()) throw CoverError("seed face " + std::to_string(face) + " does not exist");
  edit([&](SceneParams& p) { p.seed_face = face; });
}

void Scene::edit_cut_graph(const CutGraphEdit& e) {
  edit([&](SceneParams& p) { p.cut_edits.push_back(e); });
}
void Scene::edit_cut_graph_at(int face, int edge) {
  edit_cut_graph(cut_graph_edit_at(cover_base(), cover_->cut, face, edge));
}
void Scene::clear_cut_edits() {
  edit([](SceneParams& p) { p.cut_edits.clear(); });
}

void Scene::begin_gesture() { gesture_ = Gesture{params_, revision_}; }

void Scene::end_gesture() {
  if (!gesture_) return;
  if (gesture_->revision != revision_) {
    undo_.push_back(std::move(gesture_->before));
    redo_.clear();
  }
  gesture_.reset();
}

bool Scene::undo() {
  end_gesture();
  if (undo_.empty()) return false;
  commit(undo_.back(), History::undo);
  return true;
}

bool Scene::redo() {
  end_gesture();
  if (redo_.empty()) return false;
  commit(redo_.back(), History::redo);
  return true;
}

}  // namespace bcs
