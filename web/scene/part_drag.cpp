#include "web/scene/part_drag.h"

#include <chrono>
#include <numbers>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/stopwatch.h"

namespace bcs::web {

void PartDrag::begin(Scene& scene, PartDragKind kind, int index, const LayerTransform& start) {
  kind_ = kind;
  index_ = index;
  start_ = start;
  aim_ = Vec3::Zero(), aimed_ = false;
  turn_deg_ = 0;
  figures_ = {};
  revision_ = scene.revision();
  scene.begin_gesture();
}

void PartDrag::begin_station(Scene& scene, int component) {
  const std::vector<LayerTransform>& stations = scene.realization().layout.stations;
  if (component < 0 || component >= static_cast<int>(stations.size()))
    throw Error("docking station " + std::to_string(component) + " does not exist");
  begin(scene, PartDragKind::station, component, stations[component]);
}

void PartDrag::begin_layer(Scene& scene, int layer) {
  if (layer < 0 || layer >= scene.params().N) throw Error("layer " + std::to_string(layer) + " does not exist");
  const RealizationStage& r = scene.realization();
  const std::vector<LayerTransform>& placed =
      r.mode == RealizationMode::tubes ? r.layout.layers : scene.params().layer_transforms;
  begin(scene, PartDragKind::layer, layer, layer < static_cast<int>(placed.size()) ? placed[layer] : LayerTransform{});
}

void PartDrag::begin_handle(Scene& scene, int handle) {
  const std::vector<HandleMotion>& motions = scene.params().deformation.motions;
  if (handle < 0 || handle >= static_cast<int>(motions.size())) throw Error("handle " + std::to_string(handle) + " does not exist");
  LayerTransform start;
  start.translate = motions[handle].translate;
  start.rotate_deg = motions[handle].rotate_deg;
  begin(scene, PartDragKind::handle, handle, start);
}

bool PartDrag::move_to(SceneJobs& jobs, const Vec3& d, double turn_deg, bool report) {
  LayerTransform t = start_;
  for (int a = 0; a < 3; ++a) t.translate[a] += d[a];
  if (turn_deg != 0) {  // a turn about a world axis, composed with the rotation it began with
    const Eigen::Matrix3d turn(Eigen::AngleAxisd(turn_deg * std::numbers::pi / 180, Vec3::Unit(turn_axis_)));
    t = layer_transform_of(turn * layer_rotation(t), Vec3(t.translate[0], t.translate[1], t.translate[2]), t.scale);
  }
  const PartDragKind kind = kind_;
  const int i = index_;
  return jobs.run(
      [&](Scene& s) {
        if (kind == PartDragKind::station) s.move_station(i, Vec3(t.translate[0], t.translate[1], t.translate[2]));
        else if (kind == PartDragKind::layer) s.set_layer_transform(i, t);
        else s.set_handle_motion(i, HandleMotion{t.translate, t.rotate_deg});
      },
      report);
}

bool PartDrag::update(SceneJobs& jobs, const std::function<void()>& upload) {
  if (!active() || !aimed_) return false;
  aimed_ = false;
  const auto t0 = std::chrono::steady_clock::now();
  // A refused place leaves the part where it is, silently: the pointer moves on. Only the
  // release reports.
  if (!move_to(jobs, aim_, turn_deg_, false)) return false;
  upload();
  const double ms = ms_since(t0);
  ++figures_.moves;
  figures_.last_ms = ms;
  figures_.max_ms = std::max(figures_.max_ms, ms);
  figures_.total_ms += ms;
  return true;
}

bool PartDrag::end(Scene& scene, SceneJobs& jobs, bool cancel) {
  if (!active()) return false;
  if (cancel) {
    if (scene.revision() != revision_) move_to(jobs, Vec3::Zero(), 0, true);
  }
  else if (aimed_) move_to(jobs, aim_, turn_deg_, true);
  index_ = -1;
  aimed_ = false;
  scene.end_gesture();
  return scene.revision() != revision_;
}

}  // namespace bcs::web
