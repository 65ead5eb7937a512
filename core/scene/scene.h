#pragma once
// A Scene owns the parameters of every stage of the pipeline (scene_params.h) and caches
// each stage's result: mesh -> field -> cover. An edit recomputes only what follows it
// (changing a singularity keeps the mesh and its factorised field solver; changing the layer
// layout rebuilds nothing). Every edit is transactional: the new stages are computed first,
// and if anything throws (an impossible singularity set, a broken file, a cover too large),
// the scene is left exactly as it was and the error propagates with its one-line message.
// Undo/redo restore parameter snapshots. No GL here: the web app reads the stages.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/cover/cover_memory.h"
#include "core/cover/cut_graph.h"
#include "core/cover/edit_cut_graph.h"
#include "core/cover/safe_base.h"
#include "core/cover/verify_cover.h"
#include "core/field/field_analysis.h"
#include "core/field/prescribed_field.h"
#include "core/mesh/homology.h"
#include "core/scene/scene_params.h"

namespace bcs {

struct MeshStage {
  TriangleSoup soup;
  SurfaceMesh base;
  std::vector<DualLoop> generators;
  std::unique_ptr<PrescribedFieldSolver> solver;  // factorised once per mesh
};

struct FieldStage {
  SurfaceMesh mesh;                  // the base the field lives on (refined if needed)
  std::vector<DualLoop> generators;  // on `mesh`
  RosyField field;
  FieldAnalysis analysis;            // measured from `field`
  int faces_added = 0;
};

struct CoverStage {
  SafeBase safe;       // the base the cover maps onto (singular edges split)
  CutGraph cut;
  BranchedCover cover;
  CoverReport report;  // verified: build throws unless every check holds
  double safe_ms = 0, build_ms = 0, verify_ms = 0;
};

// Largest cover a scene builds (faces); above it the edit is refused with the figure.
constexpr long long kMaxSceneCoverFaces = 4'000'000;

SceneParams default_scene_params();

class Scene {
 public:
  // Loads `params` (sample meshes need their bytes: the app fetches them). Throws like apply.
  explicit Scene(SceneParams params = default_scene_params(), const std::string* sample_bytes = nullptr);

  const SceneParams& params() const { return params_; }
  const MeshStage& mesh() const { return *mesh_; }
  const FieldStage& field() const { return *field_; }
  const CoverStage& cover() const { return *cover_; }
  // Increments on every successful change; `*_revision` say which stages changed.
  int revision() const { return revision_; }
  int mesh_revision() const { return mesh_revision_; }
  int field_revision() const { return field_revision_; }

  // Replace all parameters (a scene file or URL). Throws Error and keeps the current scene.
  void apply(SceneParams next, const std::string* sample_bytes = nullptr);
  // Change some parameters: `change` edits a copy; then as apply.
  void edit(const std::function<void(SceneParams&)>& change);

  // Field edits (vertex ids of the mesh as read).
  void set_n(int N, std::string* what_changed = nullptr);
  void set_field_mode(const std::string& mode);  // prescribed starts from the current singularities
  void add_pair(int plus, int minus);
  void move_singularity(int from, int to);
  void remove_pair(int a, int b);
  void merge_singularities(int a, int b);
  void split_singularity(int v, int part, int to);
  void set_holonomy(int generator, std::optional<int> k);
  void set_seed_face(int face);
  // Cut-graph edits (ids of cover().safe.mesh): the cover is rebuilt and must keep its
  // topology (InternalError otherwise). `edit_cut_graph_at` picks the edit a click next to
  // `edge` of `face` asks for (cut_graph_edit_at).
  void edit_cut_graph(const CutGraphEdit& e);
  void edit_cut_graph_at(int face, int edge);
  void clear_cut_edits();

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

 private:
  struct Stages;
  void commit(SceneParams next, const std::string* sample_bytes, bool record_undo);

  SceneParams params_;
  std::shared_ptr<MeshStage> mesh_;
  std::shared_ptr<FieldStage> field_;
  std::shared_ptr<CoverStage> cover_;
  std::vector<SceneParams> undo_, redo_;
  int revision_ = 0, mesh_revision_ = 0, field_revision_ = 0;
};

// The stages of a mesh + field, as the CLI and the scene both build them: safe base, the
// memory check (CoverError above `memory_limit_mb`), cut graph (then `cut_edits` applied in
// order; CoverError for one that does not fit), cover, verification (throws CoverError unless
// every check holds).
CoverStage build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                                int seed_face = -1, std::int64_t memory_limit_mb = kDefaultCoverMemoryLimitMB,
                                const std::vector<CutGraphEdit>& cut_edits = {});

}  // namespace bcs
