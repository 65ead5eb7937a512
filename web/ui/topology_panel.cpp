// The "Topology" window: the cover report's numbers, Riemann-Hurwitz filled in, every check.
#include <string>

#include "core/cover/cover_report_summary.h"
#include "imgui.h"
#include "web/platform/ui_items.h"
#include "web/scene/scene_view.h"
#include "web/ui/panel_layout.h"
#include "web/ui/scene_panels.h"

namespace bcs::web {

namespace {
void check_row(const char* name, bool ok) {
  ImGui::TextColored(ok ? ImVec4(0.0f, 0.55f, 0.35f, 1) : ImVec4(0.8f, 0.2f, 0.1f, 1), "%s %s", ok ? "ok " : "FAIL", name);
}

void topology_details(const Scene& s, const CoverReport& r, const SurfaceMesh& b) {
  if (ImGui::BeginTable("counts", 5, ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"", "V", "E", "F", "chi"}) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(h);
    }
    const int rows[2][4] = {{b.num_vertices(), b.num_edges(), b.num_faces(), b.euler_characteristic()},
                            {r.vertices, r.edges, r.faces, r.chi_cover}};
    const char* names[2] = {"base S", "cover B"};
    for (int i = 0; i < 2; ++i) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(names[i]);
      for (int j = 0; j < 4; ++j) {
        ImGui::TableNextColumn();
        ImGui::Text("%d", rows[i][j]);
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("N = %d sheets", r.N);
  ImGui::Text("cover: %d component%s, genus %s", r.components, r.components == 1 ? "" : "s", components_genus_text(r).c_str());
  ImGui::Separator();
  ImGui::TextUnformatted("Riemann-Hurwitz:");
  ImGui::TextUnformatted(kRiemannHurwitzFormula);
  ImGui::Text("%s  %s", riemann_hurwitz_text(r).c_str(), r.riemann_hurwitz_holds ? "holds" : "FAILS");
  ImGui::Separator();
  check_row("closed", r.closed);
  ImGui::SameLine();
  check_row("manifold", r.manifold);
  ImGui::SameLine();
  check_row("orientable", r.orientable);
  check_row("covering map", r.covering_map);
  ImGui::SameLine();
  check_row("Riemann-Hurwitz", r.riemann_hurwitz_holds);
  check_row("preimages gcd(k,N)", preimages_as_expected(r));
  ImGui::SameLine();
  check_row("lifted indices", r.lifted_indices);
  const auto& fa = s.field().analysis;
  ImGui::Separator();
  ImGui::Text("Poincare-Hopf: sum k = %lld = N chi = %d  %s", fa.sum_k, r.N * s.input_mesh().euler_characteristic(),
              fa.poincare_hopf ? "ok" : "FAILS");
  // Measured on the realized mesh (for tubes the refined cover), as placed in space.
  const RealizationStage& z = s.realization();
  ImGui::Separator();
  if (!z.measured()) {
    ImGui::Text("realization %s: not measured yet", enum_name(kRealizationModeNames, z.mode));
  } else {
    const CoverReport& m = z.check->report;
    ImGui::Text("realization %s: chi %d, %d comp., genus %s, %s", enum_name(kRealizationModeNames, z.mode), m.chi_cover,
                m.components, m.genus ? std::to_string(*m.genus).c_str() : "-", z.check->ok() ? "checks hold" : "CHECK FAILS");
    ImGui::Text("self-intersections: %lld pairs of crossing triangles", *z.self_intersections);
  }
}

// Two lines for a small screen: both Euler characteristics and the cover's shape, then
// Riemann-Hurwitz with its numbers and whether every check holds.
void topology_summary(const CoverReport& r, const SurfaceMesh& b) {
  ImGui::Text("chi(S) %d, N %d: chi(B) %d, %d comp., genus %s", b.euler_characteristic(), r.N, r.chi_cover, r.components,
              components_genus_text(r, ",").c_str());
  const bool all = all_checks_hold(r);
  ImGui::Text("RH %s", riemann_hurwitz_text(r).c_str());
  ImGui::SameLine();
  check_row(all ? "all checks" : "a check", all);
}
}  // namespace

void draw_topology_panel(const SceneView& view) {
  const Scene& s = view.scene();
  const CoverReport& r = s.cover().report;
  const SurfaceMesh& b = s.cover().safe.mesh;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const PanelLayout& layout = panel_layout();
  // Compact: under the folded View title, the width of the canvas.
  if (layout.compact) place_panel("Topology", ImVec2(kPanelMargin, 36), ImVec2(0, 0), ImVec2(0, 0), size);
  else place_panel("Topology", ImVec2(size.x - kPanelMargin, kPanelMargin), ImVec2(1, 0), ImVec2(0, 0), size);
  ImGui::Begin("Topology", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  note_ui_item("Topology");
  note_ui_window("Topology");
  if (layout.compact) {
    topology_summary(r, b);
    if (ImGui::TreeNode("details")) {
      topology_details(s, r, b);
      ImGui::TreePop();
    }
  } else {
    topology_details(s, r, b);
  }
  ImGui::End();
}

}  // namespace bcs::web
