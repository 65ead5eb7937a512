#pragma once
// Dragging a part of the realized cover: a docking station (tubes) or a layer (stacked,
// laplacian, tubes) follows the pointer in the plane through where it was grabbed, parallel
// to the screen; a deformation handle follows a gizmo arrow along its axis, or turns about a
// world axis with a gizmo ring. The caller turns each pointer position into a world offset
// (aim) or a turn (aim_turn) from where the drag began; update() makes
// at most one edit per frame (Scene::move_station, Scene::set_layer_transform: a
// re-placement, nothing rebuilt; Scene::set_handle_motion: a back-substitution) and times
// it with its upload.
// The whole drag is one undo step (a scene gesture); a cancelled drag puts the part back.
// No GL.
#include <functional>

#include "core/realize/layer_transform.h"
#include "web/scene/scene_jobs.h"

namespace bcs::web {

enum class PartDragKind { station, layer, handle };
inline constexpr EnumName<PartDragKind> kPartDragKindNames[] = {
    {PartDragKind::station, "station"}, {PartDragKind::layer, "layer"}, {PartDragKind::handle, "handle"}};

// The per-move figures of the last drag (state().scene.partDrag): each move is one edit and
// the upload of what it re-placed.
struct PartMoveFigures {
  int moves = 0;
  double last_ms = 0, max_ms = 0, total_ms = 0;
  double mean_ms() const { return moves ? total_ms / moves : 0; }
};

class PartDrag {
 public:
  // A station of the tube realization, from where it is now.
  void begin_station(Scene& scene, int component);
  // A layer, from its placement now (tubes: its place in the tube layout; else its transform).
  void begin_layer(Scene& scene, int layer);
  // A deformation handle, from its motion now: the offset is added to its translation.
  void begin_handle(Scene& scene, int handle);
  bool active() const { return index_ >= 0; }
  PartDragKind kind() const { return kind_; }
  int index() const { return index_; }  // the component or the layer
  void aim(const Vec3& offset) { aim_ = offset, aimed_ = true; }
  // A handle: turned by `degrees` about the world axis `axis` (0 x, 1 y, 2 z) through its
  // centre, after its rotation when the drag began.
  void aim_turn(int axis, double degrees) { turn_axis_ = axis, turn_deg_ = degrees, aimed_ = true; }
  // Once per frame: moves the part by the latest aim; `upload` (the GPU sync) is timed with
  // the edit. Returns whether the scene changed.
  bool update(SceneJobs& jobs, const std::function<void()>& upload);
  // Makes the last move (or, `cancel`, puts the part back) and closes the gesture; returns
  // whether the scene changed over the drag.
  bool end(Scene& scene, SceneJobs& jobs, bool cancel);
  const PartMoveFigures& figures() const { return figures_; }

 private:
  bool move_to(SceneJobs& jobs, const Vec3& offset, double turn_deg, bool report);
  PartDragKind kind_ = PartDragKind::station;
  int index_ = -1;
  void begin(Scene& scene, PartDragKind kind, int index, const LayerTransform& start);
  LayerTransform start_;  // the placement (a handle: its motion) when the drag began
  Vec3 aim_{0, 0, 0};
  int turn_axis_ = 2;
  double turn_deg_ = 0;
  bool aimed_ = false;
  int revision_ = 0;
  PartMoveFigures figures_;
};

}  // namespace bcs::web
