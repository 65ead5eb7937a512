#pragma once
// The app's Scene (core/scene/scene.h) made visible, as the thin owner of its pieces:
//  - SceneJobs (scene_jobs.h): edits at once or staged over frames, with their figures;
//  - DrawnSurfaces (drawn_surfaces.h): the GPU buffers of the base and the cover's layers;
//  - SceneLayout (scene_layout.h): arrangement and layer layout as model matrices;
//  - ConstructionView (construction_view.h): the construction step shown;
//  - PickState (scene_picking.h): fibers, hover, the two-click tools' first vertex;
//  - SingularityDrag (singularity_drag.h): a singularity glyph being dragged;
//  - PartDrag, CoverStroke, HandleSelection (part_drag.h, cover_stroke.h, handle_selection.h):
//    the cover tools' drags, strokes and selected handle triangles;
//  - the overlay options (scene_overlay.h draws the glyphs; scene_state.h writes state()).
// SceneView ties them: it routes clicks and hovers to tools and fibers, keeps the layout in
// step with the scene, and places things in the world. Drawn surfaces: id 0 = the cover base,
// id 1 + l = cover layer l. Every number shown comes from the core's stages (CoverReport,
// FieldAnalysis), never recomputed here.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/cover_export.h"
#include "core/scene/scene.h"
#include "web/render/render_layer.h"
#include "web/scene/construction_view.h"
#include "web/scene/cover_parts.h"
#include "web/scene/cover_stroke.h"
#include "web/scene/handle_selection.h"
#include "web/scene/part_drag.h"
#include "web/scene/drawn_surfaces.h"
#include "web/scene/scene_jobs.h"
#include "web/scene/loop_trace.h"
#include "web/scene/scene_layout.h"
#include "web/scene/scene_overlay.h"
#include "web/scene/scene_picking.h"
#include "web/scene/singularity_drag.h"

namespace bcs::web {

enum class CoverColouring { layer, component };
inline constexpr EnumName<CoverColouring> kCoverColouringNames[] = {{CoverColouring::layer, "layer"},
                                                                    {CoverColouring::component, "component"}};

class SceneView {
 public:
  explicit SceneView(SceneJobs::Listener listener);

  Scene& scene() { return *scene_; }
  const Scene& scene() const { return *scene_; }
  SceneJobs& jobs() { return jobs_; }
  const SceneJobs& jobs() const { return jobs_; }
  bool visible() const { return visible_; }
  void set_visible(bool on) { visible_ = on; }

  // Re-uploads what changed since the last call (needs the GL context); a new cover drops the
  // fiber, hover and pending click (their ids were of the old one).
  void sync_gpu();
  // The WebGL context was lost: the drawn surfaces' buffers are dropped, so that the next
  // sync_gpu() uploads them all again (the scene and every view choice are kept).
  void graphics_lost();
  static constexpr int kMeasureAtOnceFaces = 80000;  // realized covers up to this are measured in sync_gpu
  const DrawnSurfaces& surfaces() const { return surfaces_; }
  void show_lic_fields(LicView& lic) { surfaces_.show_lic_fields(lic); }

  // The layout drawn: read from the scene after each edit; the sliders edit layout().layers
  // live and commit_layout() stores it in the scene (one undo step, rebuilds nothing).
  SceneLayout& layout() { return layout_; }
  const SceneLayout& layout() const { return layout_; }
  bool commit_layout();  // false when refused (reported)
  ConstructionView& construction() { return construction_; }
  const ConstructionView& construction() const { return construction_; }
  OverlayOptions overlay;
  // Cover layers in their own palette colours, or in their component's (a connected cover
  // then shows one colour, two components two): what the page's "colour by component" sets.
  CoverColouring colour_by = CoverColouring::layer;
  int layer_component(int layer) const;
  std::string component_label() const;  // "cover: connected (1 component)", "cover: 2 components"

  SceneTool tool() const { return tool_; }
  // Chooses the click tool; the cut-graph tool also shows the essential cut graph it edits.
  void set_tool(SceneTool t);

  // What the passes draw (translucent: every layer at `opacity`).
  std::vector<SurfaceLayer> layers(bool translucent, float opacity) const;
  BoundingSphere bounds() const;
  glm::mat4 model(int surface) const;
  // World corners of `face` of drawn surface `surface`, or nullopt for an unknown one. On a
  // realization (realized()) a layer's are its realized corners, with the ids of the
  // realization's cover (drawn_cover()) through the drawn surfaces' face lists; the base's
  // stay the scene cover base's.
  std::optional<std::array<glm::vec3, 3>> world_triangle(int surface, int face) const;
  // The part a drawn cover face shows (cover_parts.h), nullopt off the cover.
  std::optional<CoverPart> part_at(int surface, int face) const;
  // World centroid of cover face `cover_face` of realization().cover, as drawn.
  glm::vec3 cover_face_world(int cover_face) const;
  // World centre of docking station `component` (tubes), nullopt without one.
  std::optional<glm::vec3> station_world(int component) const;
  // The drawn surface of layer l's faces, as a model matrix maps the realization to the world.
  glm::mat4 realization_model() const { return model(1); }
  glm::vec3 base_vertex_world(int v) const;
  int nearest_vertex(int base_face, const glm::vec3& world) const;

  // A click at world point `p` on (surface, face). Returns true when a tool used the click
  // (the camera should then not move).
  bool on_pick(int surface, int face, const glm::vec3& p);
  // Pins the fiber over base vertex `vertex` (when >= 0) or over the centre of base face
  // `face` (ids of drawn_cover()'s base), as a click there would, for pages and lessons that have
  // no screen point (keyboard, screen readers). Returns false when the id does not exist.
  bool pin_base_fiber(int vertex, int face);
  // The pointer rests on a singularity glyph (`vertex` >= 0), a ramification glyph
  // (`cover_vertex` >= 0) or on (surface, face) at world point `p` (face < 0: on nothing).
  // Returns whether what is shown changed.
  bool on_hover(int vertex, int surface, int face, const glm::vec3& p, int cover_vertex = -1);
  // The realization places the cover's vertices itself (drawn at its positions, with its
  // cover: for tubes the one on the refined base).
  bool realized() const;
  // The cover drawn (the realization's when realized(), for tubes on the refined base) and
  // where its vertices are drawn (realized positions, or the cover's own). Fibers, hover and
  // ramification glyphs use its ids, so on a realization they sit on the drawn surface.
  const VerifiedCover& drawn_cover() const;
  const std::vector<Vec3>& drawn_positions() const;
  const PickState& picks() const { return picks_; }
  void clear_fiber() { picks_.fiber.reset(); }
  void clear_hover() { picks_.clear_hover(); }
  // The loop traced round the inflated ramification point (loop_trace.h).
  LoopTrace loop_trace;
  std::string hover_text() const;  // "" for none

  // Dragging a singularity glyph (singularity_drag.h); update_drag once per frame.
  void begin_drag(int vertex) { drag_.begin(*scene_, vertex); }
  const SingularityDrag& drag() const { return drag_; }
  void drag_to(int vertex) { drag_.aim(vertex); }
  bool update_drag() { return drag_.update(jobs_, [this] { sync_gpu(); }); }
  bool end_drag() { return drag_.end(*scene_, jobs_); }

  // The cover tools (scene_picking.h's cover_tool): a station or layer dragged (update once
  // per frame), the stroke being drawn, the selected handle triangles.
  PartDrag& part_drag() { return part_drag_; }
  const PartDrag& part_drag() const { return part_drag_; }
  bool update_part_drag() { return part_drag_.update(jobs_, [this] { sync_gpu(); }); }
  CoverStroke& stroke() { return stroke_; }
  const CoverStroke& stroke() const { return stroke_; }
  HandleSelection& selection() { return selection_; }
  const HandleSelection& selection() const { return selection_; }

  // Singular vertices of the base with their world positions (for hit tests).
  std::vector<std::pair<int, glm::vec3>> singularity_positions() const;
  struct RamificationGlyph {
    int cover_vertex = -1, layer = 0, k = 0;
    glm::vec3 local{0.0f};  // model space of its layer
  };
  // Each lift of each ramified vertex, on one layer holding it.
  std::vector<RamificationGlyph> ramification_glyphs() const;
  // Those glyphs' cover vertices at their world positions (none while the cover is hidden or
  // a construction step is shown).
  std::vector<std::pair<int, glm::vec3>> ramification_positions() const;
  glm::vec3 fiber_point_world(const Fiber& fiber, const FiberPoint& point) const;

  // The cover for files (core/scene/cover_export.h): as shown or exact (colocated).
  TriangleSoup cover_soup(CoverPositions positions) const;

 private:
  const SurfaceMesh& base() const { return scene_->cover_base(); }
  BoundingSphere base_bounds() const;
  std::optional<Fiber> fiber_at(int surface, int face, const glm::vec3& p) const;
  void tool_click(int face, const glm::vec3& p);

  std::unique_ptr<Scene> scene_;
  SceneJobs jobs_;
  DrawnSurfaces surfaces_;
  SceneLayout layout_;
  ConstructionView construction_;
  PickState picks_;
  SingularityDrag drag_;
  PartDrag part_drag_;
  CoverStroke stroke_;
  HandleSelection selection_;
  SceneTool tool_ = SceneTool::fibers;
  bool visible_ = false;
  int uploaded_revision_ = -1;  // scene revision sync_gpu last saw
  int layout_revision_ = -1;    // scene revision `layout_` was read from
};

}  // namespace bcs::web
