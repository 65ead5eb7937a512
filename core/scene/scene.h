#pragma once
// A Scene owns the parameters of every stage of the pipeline (scene_params.h) and caches
// each stage's result: mesh -> field -> cover -> realization (realization_stage.h). An edit
// recomputes only what follows it (changing a singularity keeps the mesh and its factorised
// field solver; moving a layer, a docking station or a handle re-places the realization and
// rebuilds nothing). Every edit is transactional: the new stages are computed first,
// and if anything throws (an impossible singularity set, a broken file, a cover too large),
// the scene is left exactly as it was and the error propagates with its one-line message.
// Undo/redo restore parameter snapshots. No GL here: the web app reads the stages.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cover/verified_cover.h"
#include "core/field/smoothest_field.h"
#include "core/scene/memory_budget.h"
#include "core/scene/realization_stage.h"
#include "core/scene/scene_params.h"
#include "core/scene/scene_stages.h"

namespace bcs {

// Largest cover a scene builds (faces); above it the edit is refused with the figure.
constexpr long long kMaxSceneCoverFaces = 4'000'000;
// The memory estimate a scene's cover may reach (core/cover/cover_memory.h). The web app's
// memory stops at 2 GB (-sMAXIMUM_MEMORY in cmake/wasm_flags.cmake); the other 512 MB hold
// the rest while a cover is built: the mesh stage with its factorised solvers, the scene's
// current cover (kept until the new one replaces it) and the buffers uploaded to the GPU.
// Native scenes (tests, benchmarks) use the same limit, so a scene behaves there as in the app.
constexpr std::int64_t kSceneCoverMemoryLimitMB = 1536;

// One scene change, computed in steps (read, validate, generators, factorise ~30 ms at a
// time, solve the field, one smoothest-field iteration each, safe base, stitch, verify in two
// halves, then the realization's steps), so the app can run a few per frame and show
// progress. Measuring the realization is a job of its own (Scene::measure_realization). Scene::make_job makes one;
// Scene::finish commits it. A step that throws leaves the scene as it was (drop the job).
class SceneJob {
 public:
  bool done() const { return step_ == Step::done; }
  void step();
  // The step name: what the next step computes ("reading the mesh", ..., "verifying the
  // cover: lifted indices").
  std::string step_name() const;
  double progress() const;  // 0 .. 1
  int steps_run() const { return steps_run_; }
  // The parameters the scene gets when the job is finished (e.g. the mesh source a failed
  // load tried, for a page to offer the repair the refusal names).
  const SceneParams& target() const { return next_; }

 private:
  friend class Scene;
  enum class Step {
    read_mesh, validate_mesh, generators, factorise,       // mesh
    field, smoothest_factorise, smoothest,                 // field
    safe_base, stitch, verify, verify_lifted,              // cover
    realize, measure,                                      // realization
    done
  };
  static constexpr double kStepBudgetMs = 30;  // what a factorisation step computes for
  enum class History { none, record, undo, redo };
  void advance_to_field();
  void advance_to_realization();
  SceneParams next_;
  MemoryBudget budget_;  // the scene's, when the job was made
  std::string note_;  // Scene::last_note() once committed
  History history_ = History::none;
  int start_revision_ = 0;  // the scene's revision the job was made from
  bool mesh_changed_ = false, field_changed_ = false, cover_needed_ = false, cut_only_ = false;
  bool realization_needed_ = false, same_parts_ = false, same_deformation_ = false, same_rest_ = false, measure_ = false;
  std::shared_ptr<MeshStage> mesh_;
  std::shared_ptr<FieldStage> field_;
  std::shared_ptr<VerifiedCover> cover_;  // the scene's until the last verify step replaces it
  std::unique_ptr<SmoothestFieldSolver> smoothest_;
  std::unique_ptr<CoverBuild> build_;
  std::shared_ptr<const RealizationStage> realization_;  // the scene's until a realize or measure step replaces it
  std::unique_ptr<RealizationBuild> realize_;
  std::unique_ptr<RealizationMeasure> measuring_;
  Step step_ = Step::done;
  int steps_run_ = 0, steps_total_ = 1;
};

SceneParams default_scene_params();

class Scene {
 public:
  // Loads `params` (a sample's bytes in params.mesh.data: the app fetches them). Throws like apply.
  explicit Scene(SceneParams params = default_scene_params());

  const SceneParams& params() const { return params_; }
  const MeshStage& mesh() const { return *mesh_; }
  const FieldStage& field() const { return *field_; }
  const VerifiedCover& cover() const { return *cover_; }
  // The realization of the cover in the scene's mode (its own cover for tubes: realization().cover).
  const RealizationStage& realization() const { return *realization_; }
  std::shared_ptr<const RealizationStage> realization_ptr() const { return realization_; }
  // The three meshes (BRIEF vocabulary): the input mesh (as read, made a closed manifold), the
  // field mesh (the input, refined if the field needed it), the cover base (the field mesh
  // with edges between two singular vertices split; cut edits and cover ids refer to it).
  const SurfaceMesh& input_mesh() const { return mesh_->input; }
  const SurfaceMesh& field_mesh() const { return field_->mesh; }
  const SurfaceMesh& cover_base() const { return cover_->safe.mesh; }
  // Increments on every successful change; `*_revision` say which stages changed.
  int revision() const { return revision_; }
  int mesh_revision() const { return mesh_revision_; }
  int field_revision() const { return field_revision_; }

  // Runs `edit` (one of the edit methods below) as a job instead of at once: its arguments
  // are checked now (throws as the method would), its stages are computed when the job is
  // stepped, and finish() commits it. nullptr when the edit changes nothing (undo with
  // nothing to undo); InternalError when `edit` makes more than one change (a job carries
  // one). Throws Error from finish() if the scene changed since (that job is then stale).
  std::unique_ptr<SceneJob> make_job(const std::function<void(Scene&)>& edit);
  void finish(SceneJob& job);

  // Replace all parameters (a scene file or URL). Throws Error and keeps the current scene.
  void apply(SceneParams next);
  // Change some parameters: `change` edits a copy; then as apply.
  void edit(const std::function<void(SceneParams&)>& change);

  // A new surface (a primitive, a sample or a user's file, with its bytes in source.data):
  // the field starts as the smoothest one (no singularities, holonomies, seed, cut edits or
  // layer transforms carried over: they belong to the old surface).
  void set_mesh(MeshSource source);

  // Field edits (vertex ids of the input mesh). set_n derives the singularities from the
  // design (SceneParams::design, rescale_for_n: the same whatever N's came before) and
  // returns what differs from it ("N 2 -> 3: 2 indices rounded ..."; empty for the smoothest
  // field). field_design_note() is that line for the current N ("" when N is the design's).
  std::string set_n(int N);
  std::string field_design_note() const;
  // What the last committed edit did that it was not asked for, in one line for the page
  // (set_n's rounding of indices, set_holonomy's switch to prescribed mode); "" for nothing.
  const std::string& last_note() const { return last_note_; }
  void set_field_mode(FieldMode mode);  // prescribed starts from the current singularities
  void add_pair(int plus, int minus);
  void move_singularity(int from, int to);
  void remove_pair(int a, int b);
  void merge_singularities(int a, int b);
  void split_singularity(int v, int part, int to);
  // In smoothest mode a holonomy is not a choice: set_holonomy then switches to prescribed
  // mode with the smoothest field's singularities and holonomies first, and returns a line
  // saying so ("" otherwise).
  std::string set_holonomy(int generator, std::optional<int> k);
  void set_seed_face(int face);
  // Cut-graph edits (ids of cover_base()): the cover is rebuilt and must keep its
  // topology (InternalError otherwise). `edit_cut_graph_at` picks the edit a click next to
  // `edge` of `face` asks for (cut_graph_edit_at).
  void edit_cut_graph(const CutGraphEdit& e);
  void edit_cut_graph_at(int face, int edge);
  void clear_cut_edits();

  // Realization edits (docs/realization.md). Each is one undo step and throws CoverError (one
  // line, the scene kept) when the realization cannot be built; the mode's refusals name
  // what to do. Position-only edits (layer transforms, stations, tube paths, handle motions)
  // re-place the realization and rebuild nothing.
  void set_realization(RealizationMode mode);
  void set_explode(double explode);  // 0 .. 4
  void set_connection_threshold(double radii);
  // The layer's placement: for tubes its place in the tube layout (its tubes' via points move
  // with it), for the other modes its layer transform.
  void set_layer_transform(int layer, const LayerTransform& t);
  // Tubes only (CoverError otherwise): components and layers as the realization numbers them.
  void set_tube_groups(std::vector<std::vector<int>> groups);  // input-mesh vertex ids; empty: automatic
  void set_station_placement(int component, const LayerTransform& placement);
  void move_station(int component, const Vec3& position);
  void set_tube_path(int component, int layer, const TubePath& path);
  // A stroke (3D points; unproject_stroke turns a screen stroke into them) filtered into the
  // tube's via points (filter_stroke).
  void reroute_tube(int component, int layer, const std::vector<Vec3>& stroke);
  void reset_tube_layout();
  // Handles: cover face ids of realization().cover; empty: no deformation. Motions start as
  // the identity. default_deformation_handles gives section 6's seed triangles.
  void set_deformation_handles(std::vector<std::vector<int>> handles);
  void use_default_deformation_handles();
  void set_handle_motion(int handle, const HandleMotion& motion);
  // The animation (inflation_params.h; docs/realization.md, "Animations"): kind, target
  // (a ramification point of realization().cover, -1 for the first, or a handle loop), sizes
  // and t. Built in steps (the region, its chart and factorisation); a new t is one pass over
  // the vertices and a new target shape one back-substitution, rebuilding nothing else. One
  // undo step each (play or drag t inside a gesture for one step); CoverError (one line, the
  // scene kept) for a target that is not there or bad values. kind none: no animation.
  void set_animation(const InflationParams& animation);
  void set_animation_t(double t);  // CoverError without an animation or outside 0 .. 1
  // A click on cover face `cover_face` (of realization().cover, as drawn): the ramification
  // point (or, when a handle is inflated, the handle loop) nearest it becomes the target,
  // with automatic sizes; kind none becomes ramification. CoverError when there is none.
  void set_animation_target_at(int cover_face);
  // Measures the realization (realization_stage.h: structure, lifted indices, the
  // self-intersection count) unless it is measured; no undo step. As a job (make_job) it
  // runs in steps; edits do not measure, so they show at once.
  void measure_realization();

  // A continuous edit (dragging a singularity): the edits made between begin_gesture() and
  // end_gesture() are shown as they happen but make one undo step (none when the parameters
  // end as they began).
  void begin_gesture();
  void end_gesture();

  // The device's memory budget for covers (core/scene/memory_budget.h): a cover whose
  // estimated peak exceeds it is refused before it is built. Default: none (the cover
  // memory limit, kSceneCoverMemoryLimitMB, only).
  void set_memory_budget(MemoryBudget budget) { budget_ = std::move(budget); }
  const MemoryBudget& memory_budget() const { return budget_; }

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

 private:
  using History = SceneJob::History;
  void commit(SceneParams next, History history, bool measure = false);
  std::unique_ptr<SceneJob> prepare(SceneParams next, History history, bool measure) const;
  const TubeRealization& tubes_or_throw(const char* what) const;

  SceneParams params_;
  MemoryBudget budget_;
  std::shared_ptr<MeshStage> mesh_;
  std::shared_ptr<FieldStage> field_;
  std::shared_ptr<VerifiedCover> cover_;
  std::shared_ptr<const RealizationStage> realization_;
  std::vector<SceneParams> undo_, redo_;
  int revision_ = 0, mesh_revision_ = 0, field_revision_ = 0;
  std::string pending_note_;  // set by an edit for its commit (SceneJob::note_)
  std::string last_note_;
  // While make_job runs an edit, commit() leaves its job here instead of finishing it.
  struct JobCapture {
    bool active = false;
    std::unique_ptr<SceneJob> job;
  };
  JobCapture capture_;
  struct Gesture {
    SceneParams before;
    int revision = 0;
  };
  std::optional<Gesture> gesture_;
};

}  // namespace bcs
