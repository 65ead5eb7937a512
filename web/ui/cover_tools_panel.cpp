// The Scene window's "Cover tools" section (ui/scene_panels.h): what a press and drag on the
// cover does (scene_picking.h's tools; platform/cover_pointer.h acts on them), the handle
// triangles selected, making them a deformation handle, and moving a handle with sliders
// (Scene::set_handle_motion; a drag of a slider is one undo step).
#include <algorithm>

#include "imgui.h"
#include "web/platform/ui_items.h"
#include "web/render/bounding_sphere.h"
#include "web/scene/scene_view.h"
#include "web/ui/scene_panels.h"

namespace bcs::web {

namespace {
const char* tool_hint(SceneTool t) {
  switch (t) {
    case SceneTool::move_layers: return "Drag a layer to move it (tubes: a station too).";
    case SceneTool::reroute_tube: return "Press on a tube and draw its new path.";
    case SceneTool::select_handles:
      return "Click triangles to select them, or drag a lasso round them; drag a handle's arrows to move it, its rings to turn it.";
    default: return "Drag a docking station to move it (tubes).";
  }
}

// A slider that moves handle `h` live, one undo step per drag.
bool motion_slider(SceneView& sv, const char* label, float v[3], float range) {
  const bool changed = ImGui::SliderFloat3(label, v, -range, range);
  note_ui_item(label);
  if (ImGui::IsItemActivated()) sv.scene().begin_gesture();
  if (ImGui::IsItemDeactivated()) sv.scene().end_gesture();
  return changed;
}
}  // namespace

void cover_tools_section(SceneView& sv) {
  int tool = static_cast<int>(sv.tool());
  const int before = tool;
  ImGui::TextUnformatted("Drag on the cover to:");
  const SceneTool tools[] = {SceneTool::fibers, SceneTool::move_layers, SceneTool::reroute_tube, SceneTool::select_handles};
  const char* labels[] = {"move stations", "move layers", "reroute a tube", "select handles"};
  for (int i = 0; i < 4; ++i) {
    if (i % 2) ImGui::SameLine();
    ImGui::RadioButton(labels[i], &tool, static_cast<int>(tools[i]));
    note_ui_item(std::string("tool:") + enum_name(kSceneToolNames, tools[i]));
  }
  if (tool != before) sv.set_tool(static_cast<SceneTool>(tool));
  ImGui::TextDisabled("%s", tool_hint(sv.tool()));

  const std::vector<int>& selected = sv.selection().faces();
  ImGui::Text("%d triangle%s selected", static_cast<int>(selected.size()), selected.size() == 1 ? "" : "s");
  ImGui::BeginDisabled(selected.empty());
  if (ImGui::Button("Make handle")) {
    std::vector<std::vector<int>> handles = sv.scene().params().deformation.handles;
    handles.push_back(selected);
    sv.jobs().start([handles](Scene& s) { s.set_deformation_handles(handles); }, [svp = &sv] { svp->selection().clear(); });
  }
  note_ui_item("Make handle");
  ImGui::SameLine();
  if (ImGui::Button("Clear selection")) sv.selection().clear();
  ImGui::EndDisabled();

  const DeformationParams& def = sv.scene().params().deformation;
  const int H = static_cast<int>(def.handles.size());
  if (H == 0) {
    ImGui::TextDisabled("No handles: select triangles and make one.");
    return;
  }
  static float tr[3] = {0, 0, 0}, rot[3] = {0, 0, 0};
  int& h = sv.selection().active_handle;  // the gizmo's too
  h = std::clamp(h, 0, H - 1);
  if (H > 1) ImGui::SliderInt("handle", &h, 0, H - 1);
  const HandleMotion& m = def.motions[h];
  if (!ImGui::IsAnyItemActive())
    for (int a = 0; a < 3; ++a) tr[a] = float(m.translate[a]), rot[a] = float(m.rotate_deg[a]);
  const float range = 1.5f * bounding_sphere(sv.scene().cover_base()).radius;
  bool changed = motion_slider(sv, "handle move", tr, range);
  changed = motion_slider(sv, "handle turn", rot, 180) || changed;
  if (changed) {
    HandleMotion next;
    for (int a = 0; a < 3; ++a) next.translate[a] = tr[a], next.rotate_deg[a] = rot[a];
    const int i = h;
    sv.jobs().run([&](Scene& s) { s.set_handle_motion(i, next); });
  }
  if (ImGui::Button("Remove handles")) sv.jobs().run([](Scene& s) { s.set_deformation_handles({}); });
}

}  // namespace bcs::web
