#pragma once
// A Scene owns the parameters of every stage of the pipeline (scene_params.h) and caches
// each stage's result: mesh -> field -> cover. An edit recomputes only what follows it
// (changing a singularity keeps the mesh and its factorised field solver; changing the layer
// layout rebuilds nothing). Every edit is transactional: the new stages are computed first,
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
// halves), so the app can run a few per frame and show progress. Scene::make_job makes one;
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
    done
  };
  static constexpr double kStepBudgetMs = 30;  // what a factorisation step computes for
  enum class History { none, record, undo, redo };
  void advance_to_field();
  SceneParams next_;
  History history_ = History::none;
  int start_revision_ = 0;  // the scene's revision the job was made from
  bool mesh_changed_ = false, field_changed_ = false, cover_needed_ = false, cut_only_ = false;
  std::shared_ptr<MeshStage> mesh_;
  std::shared_ptr<FieldStage> field_;
  std::shared_ptr<VerifiedCover> cover_;  // the scene's until the last verify step replaces it
  std::unique_ptr<SmoothestFieldSolver> smoothest_;
  std::unique_ptr<CoverBuild> build_;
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

  // A continuous edit (dragging a singularity): the edits made between begin_gesture() and
  // end_gesture() are shown as they happen but make one undo step (none if nothing changed).
  void begin_gesture();
  void end_gesture();

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

 private:
  using History = SceneJob::History;
  void commit(SceneParams next, History history);
  std::unique_ptr<SceneJob> prepare(SceneParams next, History history) const;

  SceneParams params_;
  std::shared_ptr<MeshStage> mesh_;
  std::shared_ptr<FieldStage> field_;
  std::shared_ptr<VerifiedCover> cover_;
  std::vector<SceneParams> undo_, redo_;
  int revision_ = 0, mesh_revision_ = 0, field_revision_ = 0;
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
