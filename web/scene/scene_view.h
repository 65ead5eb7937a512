#pragma once
// The app's Scene (core/scene/scene.h) made visible: base and cover as render layers (layer
// id 0 = the base, id 1 + l = cover layer l, each drawn from its own GpuMesh so it gets its
// own palette colour and transform), the overlay glyphs (singularities, ramification points,
// cut graphs, generator loops, the highlighted fiber), the fiber of a picked point, and the
// facts for state(). GPU buffers are rebuilt only when the scene's revision changes; layout
// and layer transforms are matrices (they never rebuild the cover). Every number shown comes
// from the core's stages (CoverReport, FieldAnalysis), never recomputed here.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/cover/construction_steps.h"
#include "core/field/face_frames.h"
#include "core/scene/scene.h"
#include "web/render/gpu_mesh.h"
#include "web/render/overlay_pass.h"
#include "web/render/render_layer.h"
#include "web/scene/lic_view.h"

namespace bcs::web {

enum class Arrangement { side_by_side, overlaid, base_only, cover_only };

// One highlighted point of a fiber: on the base (layer -1) or on cover layer `layer`.
struct FiberPoint {
  int layer = -1;
  int face = -1;          // base face (of the cover's base) it lies in
  int cover_vertex = -1;  // when the fiber is over a vertex
  int direction = -1;     // the field direction the cover face carries (cover points only)
  glm::vec3 local{0.0f};  // model-space position (before the layer's transform)
};

struct Fiber {
  std::string from;  // "base" or "cover"
  int base_face = -1;
  int base_vertex = -1;  // set when the pick snapped to a vertex
  int k = 0;             // index numerator there
  glm::vec3 bary{1.0f / 3};
  std::vector<FiberPoint> points;
};

// What the user is doing with base clicks.
enum class SceneTool { fibers, place_pair, remove_pair, merge, split, edit_cut };

// What is under the mouse (no button pressed): a singularity glyph, an essential (or, when
// shown, any) cut-graph edge of the base, or a point of a surface (its fiber is shown live
// while no clicked fiber is pinned).
struct Hover {
  std::string kind;  // "singularity" | "ramification" | "edge" | "point"
  int layer = -1;    // layer id (0 = base, 1 + l = cover layer l)
  int vertex = -1, k = 0;         // singularity (or the base vertex under a ramification point): vertex, index numerator
  int cover_vertex = -1, e = 1, lifted = 0;  // ramification point: its cover vertex, sheets meeting there, lifted index
  int edge = -1, face = -1, gap = 0;  // edge: the base edge, the face the pointer is on, the gap out of it
  std::string click;  // with the cut-graph tool: what a click here would do, or why it cannot
};

// The bridge's names of the tools ("fibers", "placePair", ..., "editCut").
const char* tool_name(SceneTool t);
std::optional<SceneTool> tool_from_name(const std::string& name);

class SceneView {
 public:
  using Reporter = std::function<void(const std::string&)>;
  explicit SceneView(Reporter report_error);

  Scene& scene() { return *scene_; }
  const Scene& scene() const { return *scene_; }
  bool visible() const { return visible_; }
  void set_visible(bool on) { visible_ = on; }

  // Runs an edit of the scene; a thrown core error is reported (one line) and the scene kept.
  // Returns whether it succeeded.
  bool run(const std::function<void(Scene&)>& edit, bool report = true);
  const std::string& last_error() const { return error_; }

  // Heavy edits in steps (core/scene/scene.h's SceneJob): `edit` is staged now (bad arguments
  // fail at once, reported, false), then each frame the app calls advance(), which runs steps
  // for a few milliseconds (at least one), commits when the job is done and calls `on_done`.
  // A direct run() drops a job in flight.
  bool start(const std::function<void(Scene&)>& edit, std::function<void()> on_done = {});
  bool busy() const { return job_ != nullptr; }
  void advance();
  void cancel_job() { job_.reset(), on_done_ = nullptr; }
  const SceneJob* job() const { return job_.get(); }
  double last_edit_ms() const { return edit_ms_; }
  double last_upload_ms() const { return upload_ms_; }

  // Re-uploads what changed since the last call (needs the GL context).
  void sync_gpu();
  // Hands LIC the fields of what is drawn (after sync_gpu, only when the buffers changed):
  // the base with its N-RoSy, each cover layer with the direction its faces carry (N = 1).
  void show_lic_fields(LicView& lic);

  Arrangement arrangement = Arrangement::side_by_side;
  SceneTool tool = SceneTool::fibers;
  // Chooses the click tool; the cut-graph tool also shows the essential cut graph it edits.
  void set_tool(SceneTool t);
  bool show_cut_graph = false, show_essential = true, show_generators = true, show_glyphs = true;
  // Per-face direction glyphs: the N directions from base face centroids, the one direction
  // each cover face carries on the layers; on a subset of faces when there are many.
  bool show_directions = false;
  static constexpr int kMaxDirectionFaces = 600;  // faces with glyphs: more would be a blur
  int direction_face_stride() const;  // every how many faces a glyph is drawn

  std::vector<SurfaceLayer> layers(bool translucent, float opacity, int picked_layer, int picked_face) const;
  BoundingSphere bounds() const;
  glm::mat4 model(int layer_id) const;
  // World corners of `face` of layer `layer_id`, or nullopt for an unknown layer/face.
  std::optional<std::array<glm::vec3, 3>> world_triangle(int layer_id, int face) const;

  // A click at world point `p` on (layer_id, face). Returns true when the click was used by a
  // tool (the camera should then not move).
  bool on_pick(int layer_id, int face, const glm::vec3& p);
  const std::optional<Fiber>& fiber() const { return fiber_; }
  void clear_fiber() { fiber_.reset(); }
  // Pins the fiber over base vertex `vertex` (when >= 0) or over the centre of base face
  // `face` (ids of the cover base), as a click there would, for pages and lessons that have
  // no screen point (keyboard, screen readers). Returns false when the id does not exist.
  bool pin_base_fiber(int vertex, int face);
  // The pointer rests on a singularity glyph (`vertex` >= 0) or on (layer_id, face) at world
  // point `p` (face < 0: on nothing). Returns whether what is shown changed.
  bool on_hover(int vertex, int layer_id, int face, const glm::vec3& p, int cover_vertex = -1);
  const std::optional<Hover>& hover() const { return hover_; }
  void clear_hover() { hover_.reset(), hover_fiber_.reset(); }
  // One line for the hover tooltip ("" for none).
  std::string hover_text() const;
  std::optional<int> pending_vertex() const { return pending_; }

  // Dragging a singularity: start when a glyph is under the pointer (`vertex`); while the
  // pointer moves the singularity follows it live (update_drag, once per frame: re-solve,
  // rebuild, upload) as long as one such move takes under kLiveDragMs, else the target is
  // previewed and the move made on release. The whole drag is one undo step; a cancelled
  // drag puts the singularity back.
  static constexpr double kLiveDragMs = 80;
  void begin_drag(int vertex);
  bool dragging() const { return drag_from_ >= 0; }
  int drag_source() const { return drag_from_; }
  int drag_target() const { return drag_to_; }
  void drag_to(int vertex) { drag_to_ = vertex; }
  bool update_drag();  // returns whether the scene changed
  bool end_drag();     // returns whether the scene changed over the whole drag
  // Singular vertices of the base with their world positions (for hit tests).
  std::vector<std::pair<int, glm::vec3>> singularity_positions() const;
  // Ramification points drawn on the cover: cover vertex and world position (none while the
  // cover is hidden or a construction step is shown).
  std::vector<std::pair<int, glm::vec3>> ramification_positions() const;
  struct RamificationGlyph {
    int cover_vertex = -1, layer = 0, k = 0;
    glm::vec3 local{0.0f};  // model space of its layer
  };
  // Each lift of each ramified vertex, on one layer holding it.
  std::vector<RamificationGlyph> ramification_glyphs() const;
  int nearest_vertex(int base_face, const glm::vec3& world) const;

  // The layer layout drawn: the scene's (realization, explode, layer_transforms), edited live by
  // the sliders and committed to the scene (one undo step) when a slider is released.
  struct Layout {
    RealizationMode realization = RealizationMode::colocated;
    double explode = 0;
    std::vector<LayerTransform> transforms;
  };
  Layout layout;
  void commit_layout();  // layout -> scene params (rebuilds nothing)

  // Construction step shown (-1: the finished cover).
  int step = -1;
  int num_steps() const;
  std::string step_name() const;

  void draw_overlay(OverlayPass& pass, const FrameView& view) const;
  nlohmann::json state() const;

  // Cover as a coloured soup (for .glb) and as exact topology (for .obj).
  TriangleSoup cover_soup() const;
  std::vector<std::array<float, 3>> cover_face_colours() const;

 private:
  const SurfaceMesh& base() const { return scene_->cover().safe.mesh; }
  glm::vec3 base_position(int v) const;
  void add_fiber_points_for_vertex(Fiber& fb, int v) const;
  // The fiber through world point `p` of (layer_id, face); nullopt for an unknown layer/face.
  std::optional<Fiber> fiber_at(int layer_id, int face, const glm::vec3& p) const;
  std::optional<glm::vec3> barycentric(int layer_id, int face, const glm::vec3& p) const;
  int nearest_edge(int face, const glm::vec3& bary) const;  // base edge of `face` nearest the point
  void overlay_base(OverlayBatch& b) const;
  void overlay_steps(OverlayBatch& b) const;
  void overlay_directions(OverlayBatch& base_batch, std::vector<OverlayBatch>& layer_batches) const;

  Reporter report_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<SceneJob> job_;
  std::function<void()> on_done_;
  struct JobFigures {  // steps, total and longest are read off step_ms
    bool ok = true;
    std::string error;
    std::vector<std::pair<std::string, double>> step_ms;  // each step: its stage and time
    double total_ms() const;
    double longest_step_ms() const;
  } job_figures_, last_job_;
  bool visible_ = false;
  std::string error_;
  double edit_ms_ = 0, upload_ms_ = 0;

  int uploaded_revision_ = -1;
  int gpu_generation_ = 0, lic_generation_ = -1;  // buffers rebuilt / fields handed to LIC
  const VerifiedCover* built_from_ = nullptr;  // the cover stage the buffers show
  int layout_revision_ = -1;  // scene revision `layout` was read from
  mutable int steps_revision_ = -1;
  std::unique_ptr<GpuMesh> base_gpu_;
  std::vector<std::unique_ptr<GpuMesh>> layer_gpu_;
  FaceFrames frames_;  // of the cover's base, for the directions fibers carry
  void ensure_steps() const;
  mutable ConstructionSteps steps_;
  mutable std::vector<int> growth_rank_;  // per base face: its position in the growth order

  std::optional<Fiber> fiber_;        // pinned by a click
  std::optional<Fiber> hover_fiber_;  // under the mouse, drawn while none is pinned
  std::optional<Hover> hover_;
  std::optional<int> pending_;  // first vertex of a two-click tool
  int drag_from_ = -1, drag_to_ = -1;
  int drag_at_ = -1;        // where the dragged singularity is now
  bool drag_live_ = true;
  int drag_revision_ = 0;   // the scene's revision when the drag began
};

}  // namespace bcs::web
