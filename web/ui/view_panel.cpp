#include "web/ui/view_panel.h"

#include "imgui.h"
#include "web/platform/builtin_meshes.h"
#include "web/platform/ui_items.h"
#include "web/ui/panel_layout.h"

namespace bcs::web {

ViewPanelEdits draw_view_panel(ViewOptions& o, const MeshFacts* mesh, int requested_faces,
                               bool peeling_supported) {
  ViewPanelEdits edits;
  const PanelLayout& layout = panel_layout();
  place_panel("View", ImVec2(kPanelMargin, kPanelMargin), ImVec2(0, 0), ImVec2(200, 0), ImVec2(300, 10000));
  ImGui::SetNextWindowCollapsed(layout.compact, layout.cond);
  const bool open = ImGui::Begin("View", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  note_ui_item("View");
  note_ui_window("View");
  if (!open) {
    ImGui::End();
    return edits;
  }
  ImGui::PushItemWidth(130);
  if (mesh) {
    if (ImGui::BeginCombo("Mesh", mesh->name.c_str())) {
      for (const auto& name : builtin_mesh_names())
        if (ImGui::Selectable(name.c_str(), name == mesh->name)) edits.mesh = name;
      ImGui::EndCombo();
    }
    note_ui_item("Mesh");
    static int faces = 0;
    if (!ImGui::IsAnyItemActive()) faces = requested_faces;
    ImGui::SliderInt("Faces", &faces, 32, 20000, "%d", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemDeactivatedAfterEdit()) edits.faces = faces;
    note_ui_item("Faces");
  }
  ImGui::Checkbox("Wireframe", &o.wireframe);
  note_ui_item("Wireframe");
  ImGui::SameLine();
  ImGui::Checkbox("Silhouettes", &o.silhouette);
  note_ui_item("Silhouettes");
  int mode = static_cast<int>(o.mode);
  if (ImGui::Combo("Look", &mode, "Opaque\0Translucent: depth peeling\0Translucent: plain blending\0"))
    o.mode = static_cast<SurfaceMode>(mode);
  note_ui_item("Look");
  if (o.mode != SurfaceMode::opaque) {
    ImGui::SliderFloat("Opacity", &o.opacity, 0.05f, 1.0f, "%.2f");
    if (o.mode == SurfaceMode::peeling) {
      if (peeling_supported) {
        ImGui::SliderInt("Peels", &o.peels, 1, 16);
        ImGui::SameLine();
        ImGui::TextDisabled("(%d layers)", 2 * o.peels);
      } else {
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 240);
        ImGui::TextColored(ImVec4(0.6f, 0.25f, 0.0f, 1.0f),
                           "Depth peeling needs float render targets (EXT_color_buffer_float, "
                           "EXT_float_blend), which this browser lacks: using sorted blending.");
        ImGui::PopTextWrapPos();
        note_ui_item("Peeling unsupported");
      }
    }
  }
  ImGui::ColorEdit3("Surface", &o.surface_colour.x, ImGuiColorEditFlags_NoInputs);
  ImGui::SameLine();
  ImGui::ColorEdit3("Background", &o.background.x, ImGuiColorEditFlags_NoInputs);
  int up = o.up == UpAxis::z ? 0 : 1;
  if (ImGui::Combo("Up axis", &up, "Z\0Y\0")) {
    o.up = up == 0 ? UpAxis::z : UpAxis::y;
    edits.up_changed = true;
  }
  ImGui::PopItemWidth();
  if (ImGui::Button("Reset view (R)")) edits.reset_camera = true;
  note_ui_item("Reset view");
  if (mesh) {
    ImGui::Separator();
    ImGui::Text("V %d   E %d   F %d", mesh->vertices, mesh->edges, mesh->faces);
    ImGui::Text("chi = V - E + F = %d", mesh->euler_characteristic);
  }
  ImGui::End();
  return edits;
}

}  // namespace bcs::web
