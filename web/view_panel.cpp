#include "web/view_panel.h"

#include "imgui.h"
#include "web/builtin_meshes.h"

namespace bcs::web {

ViewPanelEdits draw_view_panel(ViewOptions& o, const MeshFacts& mesh, int requested_faces,
                               const std::string& renderer_note) {
  ViewPanelEdits edits;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(300, 10000));
  if (!ImGui::Begin("View", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return edits;
  }
  ImGui::PushItemWidth(130);
  if (ImGui::BeginCombo("Mesh", mesh.name.c_str())) {
    for (const auto& name : builtin_mesh_names())
      if (ImGui::Selectable(name.c_str(), name == mesh.name)) edits.mesh = name;
    ImGui::EndCombo();
  }
  static int faces = 0;
  if (!ImGui::IsAnyItemActive()) faces = requested_faces;
  ImGui::SliderInt("Faces", &faces, 32, 20000, "%d", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) edits.faces = faces;
  ImGui::Checkbox("Wireframe", &o.wireframe);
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
  ImGui::Separator();
  ImGui::Text("V %d   E %d   F %d", mesh.vertices, mesh.edges, mesh.faces);
  ImGui::Text("chi = V - E + F = %d", mesh.euler_characteristic);
  if (!renderer_note.empty()) ImGui::TextDisabled("%s", renderer_note.c_str());
  ImGui::End();
  return edits;
}

}  // namespace bcs::web
