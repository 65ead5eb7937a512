#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/common/error.h"
#include "core/animate/handle_loops.h"
#include "core/mesh/primitives.h"
#include "core/scene/animation_targets.h"
#include "core/realize/tube_path.h"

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

// The realization's parameters that name parts of a cover (groups, the tube layout, handles)
// lose their meaning when what they name changes; the change's own new values are kept.
void drop_stale_realization(const SceneParams& before, SceneParams& next, bool field_stale) {
  TubeParams& t = next.tubes;
  if (t.groups == before.tubes.groups) {
    bool singular = true;  // in prescribed mode a group must name singular vertices
    for (const auto& g : t.groups)
      for (int v : g) singular = singular && k_at(next.singularities, v) != 0;
    if (!same_mesh(next.mesh, before.mesh) || next.N != before.N ||
        (next.field_mode == FieldMode::prescribed && !singular))
      t.groups.clear();
  }
  const bool tube_base_stale = field_stale || t.groups != before.tubes.groups;
  if (tube_base_stale && t.layout == before.tubes.layout) t.layout.reset();
  const bool tubes = next.realization == RealizationMode::tubes, were = before.realization == RealizationMode::tubes;
  const bool cover_stale = tubes != were || (tubes ? tube_base_stale
                                                   : field_stale || next.seed_face != before.seed_face ||
                                                         next.cut_edits != before.cut_edits);
  if (cover_stale && next.deformation == before.deformation) next.deformation = {};
  if (cover_stale && next.animation == before.animation) next.animation = {};
}

// A realization whose parts are built anew (not re-solved or re-placed) is estimated first
// (core/scene/memory_budget.h): its mode's parts, and a deformation's factorisation when its
// handles are new.
void check_realization_budget(const MemoryBudget& budget, const SceneParams& next, const VerifiedCover& cover,
                              bool same_parts, bool same_deformation) {
  const int faces = cover.safe.mesh.num_faces();
  const int max_n = static_cast<int>(std::min<long long>(kMaxRosyN, kMaxSceneCoverFaces / faces));
  if (!same_parts && next.realization == RealizationMode::laplacian)
    check_stage_budget(budget, HeavyStage::laplacian, next.N, faces, max_n);
  if (!same_parts && next.realization == RealizationMode::tubes)
    check_stage_budget(budget, HeavyStage::tubes, next.N, faces, max_n);
  if (!same_deformation && !next.deformation.handles.empty())
    check_stage_budget(budget, HeavyStage::deformation, next.N, faces, max_n);
}

}  // namespace

SceneParams default_scene_params() {
  SceneParams p;
  p.mesh = {MeshSourceKind::primitive, "torus", 1200, nullptr, {}};
  p.N = 2;
  const SurfaceMesh torus = SurfaceMesh::from_soup(make_primitive("torus", 1200));
  const auto [a, b] = far_pair(torus);
  p.singularities = normalized({{a, 1}, {b, -1}});
  return p;
}

void SceneJob::advance_to_field() {
  if (field_changed_) step_ = Step::field;
  else if (cover_needed_) step_ = Step::safe_base;
  else advance_to_realization();
}

void SceneJob::advance_to_realization() {
  step_ = realization_needed_ ? Step::realize : measure_ ? Step::measure : Step::done;
}

void SceneJob::step() {
  switch (step_) {
    case Step::read_mesh:
      mesh_ = read_soup_stage(next_.mesh);
      step_ = Step::validate_mesh;
      break;
    case Step::validate_mesh:
      if (validate_mesh_stage(*mesh_)) step_ = Step::generators;
      break;
    case Step::generators:
      if (!generators_mesh_stage(*mesh_)) break;
      // The device's budget (core/scene/memory_budget.h) before the factorisation allocates.
      check_stage_budget(budget_, HeavyStage::factorisation, 1, mesh_->input.num_faces(), 1);
      step_ = Step::factorise;
      break;
    case Step::factorise:
      if (factorise_mesh_stage(*mesh_, kStepBudgetMs)) advance_to_field();
      break;
    case Step::field:
      if (next_.field_mode == FieldMode::smoothest) {
        check_stage_budget(budget_, HeavyStage::smoothest, 1, mesh_->input.num_faces(), 1);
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
      if (smoothest_->iterate_for(kStepBudgetMs)) {
        field_ = smoothest_field_stage(*mesh_, smoothest_->field());
        smoothest_.reset();
        step_ = Step::safe_base;
      }
      break;
    case Step::safe_base: {
      // The device's budget first: its refusal offers an N within both limits.
      check_cover_budget(budget_, next_.N, field_->mesh.num_faces(),
                         static_cast<int>(std::min<long long>(kMaxRosyN, kMaxSceneCoverFaces / field_->mesh.num_faces())));
      const long long faces = static_cast<long long>(next_.N) * field_->mesh.num_faces();
      if (faces > kMaxSceneCoverFaces)
        throw CoverError("the " + std::to_string(next_.N) + "-fold cover would have " + std::to_string(faces) +
                         " triangles (the app builds up to " + std::to_string(kMaxSceneCoverFaces) +
                         "): lower N or use a coarser mesh; bcs cover builds larger ones");
      build_ = std::make_unique<CoverBuild>();
      cover_safe_base_step(*build_, field_->mesh, field_->field, field_->analysis.k, kSceneCoverMemoryLimitMB,
                           field_->geometry);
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
      advance_to_realization();
      break;
    case Step::realize:
      if (!realize_) check_realization_budget(budget_, next_, *cover_, same_parts_, same_deformation_);
      if (!realize_)
        realize_ = std::make_unique<RealizationBuild>(RealizationBuild::Input{
            realization_params(next_), field_, cover_, realization_, same_parts_, same_deformation_, same_rest_});
      realize_->step();
      if (realize_->done()) {
        realization_ = realize_->take();
        realize_.reset();
        step_ = measure_ ? Step::measure : Step::done;
      }
      break;
    case Step::measure:
      if (!measuring_) measuring_ = std::make_unique<RealizationMeasure>(realization_);
      measuring_->step();
      if (measuring_->done()) {
        realization_ = measuring_->take();
        measuring_.reset();
        step_ = Step::done;
      }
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
    case Step::validate_mesh: return validate_mesh_step_name(*mesh_);
    case Step::generators: return generators_mesh_step_name(*mesh_);
    case Step::factorise: return factorise_mesh_step_name(*mesh_);
    case Step::field: return next_.field_mode == FieldMode::smoothest ? "setting up the connection Laplacian" : "solving for the field";
    case Step::smoothest_factorise:
      return smoothest_->set_up() ? "factorising the connection Laplacian" + percent(smoothest_->prepare_progress())
                                  : "setting up the connection Laplacian" + percent(smoothest_->setup_progress());
    case Step::smoothest:
      return "smoothest field: iteration " + std::to_string(smoothest_->stats().iterations + 1) + " (at most " +
             std::to_string(SmoothestFieldSolver::kMaxIterations) + "), " +
             (smoothest_->solved() ? std::string("Rayleigh-Ritz")
                                   : "solving " + std::to_string(static_cast<int>(100 * smoothest_->solve_progress())) + "%");
    case Step::safe_base: return "splitting singular edges, matching";
    case Step::stitch: return "growing the cut graph, stitching " + std::to_string(next_.N) + " layers";
    case Step::verify: return "verifying the cover: closed, manifold, Riemann-Hurwitz";
    case Step::verify_lifted: return "verifying the cover: lifted indices";
    case Step::realize: return realize_ ? realize_->step_name() : "placing the realization";
    case Step::measure: return measuring_ ? measuring_->step_name() : "measuring the realization: closed, manifold, genus";
    case Step::done: return "done";
  }
  return "";
}

double SceneJob::progress() const {
  return done() ? 1.0 : std::min(0.99, static_cast<double>(steps_run_) / steps_total_);
}

std::unique_ptr<SceneJob> Scene::prepare(SceneParams next, History history, bool measure) const {
  check_rosy_n(next.N);
  auto job = std::make_unique<SceneJob>();
  job->budget_ = budget_;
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
  job->realization_ = realization_;
  const RealizationParams before = realization_params(params_), after = realization_params(next);
  job->realization_needed_ = job->cover_needed_ || !realization_ || before != after;
  job->same_parts_ = realization_ && same_realization_parts(before, after, job->field_changed_, job->cover_needed_);
  job->same_deformation_ = job->same_parts_ && same_deformation(before, after);
  job->same_rest_ = job->same_parts_ && same_rest(before, after);
  job->measure_ = measure;
  job->next_ = std::move(next);
  if (job->mesh_changed_) job->step_ = SceneJob::Step::read_mesh;
  else job->advance_to_field();
  // Steps, estimated for progress(): mesh 18 (reading, 10 of validation, 4 for the generators,
  // the geometry, the assembly in 2) + factorisation, field 1 (+ set-up, factorisation and
  // the most iterations for the smoothest), cover 4; a factorisation counts as 10 steps. A
  // smoothest iteration is a step per 30 ms: natively about one per 50k faces (its block
  // solve, then the Rayleigh-Ritz passes). A job that runs longer than the estimate shows 99%
  // until it is done.
  const long long faces = job->mesh_changed_ ? (job->next_.mesh.kind == MeshSourceKind::primitive ? job->next_.mesh.faces : 0)
                                             : job->mesh_ ? job->mesh_->input.num_faces() : 0;
  const int per_iteration = 1 + static_cast<int>(std::min<long long>(faces / 50000, 20));
  const int smoothest =
      job->next_.field_mode == FieldMode::smoothest ? 12 + SmoothestFieldSolver::kMaxIterations * per_iteration : 0;
  int realize = 0;
  if (job->realization_needed_)
    realize = job->same_parts_ ? 1 : after.mode == RealizationMode::tubes ? 10 : after.mode == RealizationMode::laplacian ? 12 : 1;
  if (job->realization_needed_ && !after.deformation.handles.empty() && !job->same_deformation_) realize += 12;
  if (job->realization_needed_ && after.animation.kind != InflationKind::none)
    realize += before.animation.kind == after.animation.kind && job->same_parts_ ? 1 : 12;
  job->steps_total_ = std::max(1, (job->mesh_changed_ ? 28 : 0) + (job->field_changed_ ? 1 + smoothest : 0) +
                                      (job->cover_needed_ ? 4 : 0) + realize + (measure ? 3 : 0));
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
  last_note_ = std::move(job.note_);
  mesh_ = std::move(job.mesh_);
  field_ = std::move(job.field_);
  cover_ = std::move(job.cover_);
  realization_ = std::move(job.realization_);
  ++revision_;
  if (job.mesh_changed_) ++mesh_revision_;
  if (job.field_changed_) ++field_revision_;
}

void Scene::commit(SceneParams next, History history, bool measure) {
  std::unique_ptr<SceneJob> job = prepare(std::move(next), history, measure);
  job->note_ = std::exchange(pending_note_, "");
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
  pending_note_.clear();  // set by `change` for the edit that commits below
  SceneParams next = params_;
  change(next);
  // Cut edits name edges of the cover base and act on the grown cut graph: a new field or
  // seed leaves them stale, unless the change set new ones itself.
  const bool field_stale = !same_mesh(next.mesh, params_.mesh) || next.N != params_.N ||
                           next.field_mode != params_.field_mode || next.singularities != params_.singularities ||
                           next.holonomy != params_.holonomy;
  const bool stale = field_stale || next.seed_face != params_.seed_face;
  if (stale && next.cut_edits == params_.cut_edits) next.cut_edits.clear();
  // Singularities changed by anything but a change of N (set_n derives them from the
  // design) are the user's new design.
  if (next.N == params_.N && next.singularities != params_.singularities && next.design == params_.design)
    next.design.reset();
  drop_stale_realization(params_, next, field_stale);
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
  next.tubes = {};
  next.deformation = {};
  next.animation = {};
  commit(std::move(next), History::record);
}

std::string Scene::set_n(int N) {
  check_rosy_n(N);
  std::string what_changed;
  edit([&](SceneParams& p) {
    if (p.field_mode == FieldMode::prescribed) {
      const FieldDesign design = p.design.value_or(FieldDesign{p.N, p.singularities});
      RescaledSingularities r = rescale_for_n(design.singularities, design.N, N, input_mesh().euler_characteristic(), 0);
      if (!r.exact) pending_note_ = r.what_changed;  // said on the page: the indices were rounded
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
  edit([&](SceneParams& p) {
    p.singularities = bcs::move_singularity(p.singularities, from, to);
    for (auto& g : p.tubes.groups)  // a moved member stays in its group
      std::replace(g.begin(), g.end(), from, to);
  });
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
  const std::string note = from_smoothest ? "switched to the designed field (the smoothest field's singularities and "
                                            "holonomies) to set loop " + std::to_string(generator) + "'s holonomy"
                                          : "";
  edit([&](SceneParams& p) {
    pending_note_ = note;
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
  return note;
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

const TubeRealization& Scene::tubes_or_throw(const char* what) const {
  if (params_.realization != RealizationMode::tubes || !realization_ || !realization_->tubes)
    throw CoverError(std::string(what) + " belong to the tube realization: set the realization to tubes first");
  return *realization_->tubes;
}

void Scene::set_realization(RealizationMode mode) {
  edit([&](SceneParams& p) { p.realization = mode; });
}

void Scene::set_explode(double explode) {
  if (!(explode >= 0 && explode <= 4)) throw CoverError("explode must be a number from 0 (colocated) to 4");
  edit([&](SceneParams& p) { p.explode = explode; });
}

void Scene::set_connection_threshold(double radii) {
  if (!(radii >= 0) || !std::isfinite(radii))
    throw CoverError("the connection threshold must be a finite number >= 0 (in bounding radii of the surface)");
  edit([&](SceneParams& p) { p.connection_threshold = radii; });
}

void Scene::set_layer_transform(int layer, const LayerTransform& t) {
  if (params_.realization == RealizationMode::tubes) {
    const TubeLayout next = layer_placed(tubes_or_throw("tube layouts"), realization_->layout, layer, t);
    edit([&](SceneParams& p) { p.tubes.layout = next; });
    return;
  }
  if (layer < 0 || layer >= params_.N)
    throw CoverError("layer " + std::to_string(layer) + " does not exist: this cover has " + std::to_string(params_.N) + " layers");
  bool finite = std::isfinite(t.scale) && t.scale > 0;
  for (int a = 0; a < 3; ++a) finite = finite && std::isfinite(t.translate[a]) && std::isfinite(t.rotate_deg[a]);
  if (!finite) throw CoverError("a layer transform needs finite numbers and a positive scale");
  edit([&](SceneParams& p) {
    if (static_cast<int>(p.layer_transforms.size()) <= layer) p.layer_transforms.resize(layer + 1);
    p.layer_transforms[layer] = t;
  });
}

void Scene::set_tube_groups(std::vector<std::vector<int>> groups) {
  edit([&](SceneParams& p) {
    p.tubes.groups = std::move(groups);
    p.tubes.layout.reset();
  });
}

void Scene::set_station_placement(int component, const LayerTransform& placement) {
  std::string note;  // where the router stopped the station short
  const TubeLayout next = station_placed(tubes_or_throw("docking stations"), realization_->layout, component, placement, &note);
  edit([&](SceneParams& p) {
    pending_note_ = note;
    p.tubes.layout = next;
  });
}

void Scene::move_station(int component, const Vec3& position) {
  const TubeRealization& r = tubes_or_throw("docking stations");
  const std::vector<LayerTransform>& stations = realization_->layout.stations;
  LayerTransform t = component >= 0 && component < static_cast<int>(stations.size()) ? stations[component] : LayerTransform{};
  t.translate = {position.x(), position.y(), position.z()};
  std::string note;
  const TubeLayout next = station_placed(r, realization_->layout, component, t, &note);
  edit([&](SceneParams& p) {
    pending_note_ = note;
    p.tubes.layout = next;
  });
}

void Scene::set_tube_path(int component, int layer, const TubePath& path) {
  const TubeLayout next = tube_routed(tubes_or_throw("tubes"), realization_->layout, component, layer, path);
  edit([&](SceneParams& p) { p.tubes.layout = next; });
}

void Scene::reroute_tube(int component, int layer, const std::vector<Vec3>& stroke) {
  const TubeRealization& r = tubes_or_throw("tubes");
  const std::vector<TubePath>& tubes = realization_->layout.tubes;
  const int t = component * r.N() + layer;
  TubePath path = layer >= 0 && layer < r.N() && t >= 0 && t < static_cast<int>(tubes.size()) ? tubes[t] : TubePath{};
  path.via = filter_stroke(stroke);
  set_tube_path(component, layer, path);
}

void Scene::reset_tube_layout() {
  edit([](SceneParams& p) { p.tubes.layout.reset(); });
}

void Scene::set_deformation_handles(std::vector<std::vector<int>> handles) {
  edit([&](SceneParams& p) {
    p.deformation.motions.assign(handles.size(), HandleMotion{});
    p.deformation.handles = std::move(handles);
  });
}

void Scene::use_default_deformation_handles() {
  set_deformation_handles(default_deformation_handles(realization_->cover->cover, realization_->cover->safe.mesh));
}

void Scene::set_handle_motion(int handle, const HandleMotion& motion) {
  const int n = static_cast<int>(params_.deformation.handles.size());
  if (handle < 0 || handle >= n)
    throw CoverError("handle " + std::to_string(handle) + " does not exist (this deformation has " + std::to_string(n) +
                     "): select handle triangles first");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(motion.translate[a]) || !std::isfinite(motion.rotate_deg[a]))
      throw CoverError("a handle motion needs finite numbers");
  edit([&](SceneParams& p) { p.deformation.motions[handle] = motion; });
}

void Scene::set_animation(const InflationParams& animation) {
  if (!(animation.t >= 0 && animation.t <= 1)) throw CoverError("the animation's t must be a number from 0 to 1");
  edit([&](SceneParams& p) { p.animation = animation; });
}

void Scene::set_animation_t(double t) {
  if (params_.animation.kind == InflationKind::none)
    throw CoverError("there is no animation to play: choose a ramification point or a handle loop to inflate first");
  InflationParams next = params_.animation;
  next.t = t;
  set_animation(next);
}

void Scene::set_animation_target_at(int cover_face) {
  const RealizationStage& r = *realization_;
  InflationParams next = params_.animation;
  if (next.kind == InflationKind::none) next.kind = InflationKind::ramification;
  if (next.kind == InflationKind::ramification) {
    const int v = ramification_point_near(r.cover->cover, r.positions(), cover_face);
    if (v < 0) throw CoverError("this cover has no ramification point to inflate: add a singularity first, or inflate a handle");
    next.ramification = {};  // the automatic sizes and shape of the new point
    next.ramification.vertex = v;
  } else {
    const std::vector<std::vector<int>> loops =
        r.handle_loops ? *r.handle_loops : cover_handle_loops(r.cover->cover, r.cover->safe.mesh);
    const int loop = handle_loop_near(r.cover->cover.mesh, loops, r.positions(), cover_face);
    if (loop < 0) throw CoverError("this cover has no handle (every component is a sphere), so there is no handle loop to inflate");
    next.handle = {};
    next.handle.loop = loop;
  }
  set_animation(next);
}

void Scene::measure_realization() {
  if (realization_->measured()) return;
  commit(params_, History::none, true);
}

void Scene::begin_gesture() { gesture_ = Gesture{params_, revision_}; }

void Scene::end_gesture() {
  if (!gesture_) return;
  // A gesture that came back to where it began (a drag cancelled, or moved there and back)
  // leaves no step that would change nothing.
  if (gesture_->revision != revision_ && !(gesture_->before == params_)) {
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
