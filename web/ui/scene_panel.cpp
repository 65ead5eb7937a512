// The "Scene" window: surface, field design, layers, cut graph and construction steps.
#include <algorithm>
#include <functional>
#include <string>

#include "core/mesh/primitives.h"
#include "imgui.h"
#include "imgui_internal.h"
#include "web/platform/app.h"
#include "web/platform/ui_items.h"
#include "web/render/palette.h"
#include "web/scene/scene_view.h"
#include "web/ui/panel_layout.h"
#include "web/ui/scene_panels.h"

namespace bcs::web {

namespace {
double g_play_last = -1;
bool g_playing = false;

void surface_section(App& app, SceneView& sv) {
  const SceneParams& p = sv.scene().params();
  static const char* names[] = {"icosphere", "torus", "genus2", "genus3", "genus4", "genus5", "genus6", "genus7", "genus8"};
  static int faces = 1200;
  const bool primitive = p.mesh.kind == MeshSourceKind::primitive;
  const std::string current = primitive ? p.mesh.name : enum_name(kMeshSourceKindNames, p.mesh.kind) + (": " + p.mesh.name);
  ImGui::PushItemWidth(140);
  if (ImGui::BeginCombo("Surface", current.c_str())) {
    for (const char* n : names)
      if (ImGui::Selectable(n, primitive && p.mesh.name == n)) {
        const std::string name = n;
        sv.jobs().start([&](Scene& s) { s.set_mesh({MeshSourceKind::primitive, name, faces, nullptr, {}}); }, [ap = &app] { ap->reset_camera(); });
      }
    ImGui::EndCombo();
  }
  note_ui_item("Surface");
  ImGui::SliderInt("Surface faces", &faces, 200, 20000, "%d", ImGuiSliderFlags_Logarithmic);
  ImGui::PopItemWidth();
  ImGui::TextDisabled("Samples and your own files: the panel beside the view.");
}

void field_section(SceneView& sv) {
  const SceneParams& p = sv.scene().params();
  static int N = 2;
  if (!ImGui::IsAnyItemActive()) N = p.N;
  ImGui::PushItemWidth(140);
  ImGui::SliderInt("N", &N, 1, 100);
  note_ui_item("N");
  const bool slider_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  static int typed = 0;
  ImGui::PushItemWidth(70);
  if (ImGui::InputInt("type N", &typed, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue) && typed > 0) N = typed, typed = 0;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Type any N from 1 and press Enter (the slider stops at 100)");
  note_ui_item("type N");
  ImGui::PopItemWidth();
  if ((slider_done || N != p.N) && !ImGui::IsAnyItemActive() && N != p.N) {
    const int target = N;
    sv.jobs().start([&](Scene& s) { s.set_n(target); });
  }
  ImGui::PopItemWidth();
  // What the last changes of N did to the design (indices rounded to the new N), in one line.
  if (const std::string note = sv.scene().field_design_note(); !note.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 260);
    ImGui::TextDisabled("%s", note.c_str());
    ImGui::PopTextWrapPos();
    note_ui_item("N note");
  }
  if (ImGui::Button("Smoothest field")) sv.jobs().start([](Scene& s) { s.set_field_mode(FieldMode::smoothest); });
  note_ui_item("Smoothest field");
  ImGui::SameLine();
  if (ImGui::Button("Designed")) sv.jobs().run([](Scene& s) { s.set_field_mode(FieldMode::prescribed); });
  ImGui::SameLine();
  ImGui::BeginDisabled(!sv.scene().can_undo());
  if (ImGui::Button("Undo")) sv.jobs().run([](Scene& s) { s.undo(); });
  note_ui_item("Undo");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!sv.scene().can_redo());
  if (ImGui::Button("Redo")) sv.jobs().run([](Scene& s) { s.redo(); });
  note_ui_item("Redo");
  ImGui::EndDisabled();

  int tool = static_cast<int>(sv.tool());
  ImGui::TextUnformatted("Click on the base to:");
  ImGui::RadioButton("see fibers", &tool, 0);
  ImGui::SameLine();
  ImGui::RadioButton("place +- pair", &tool, 1);
  ImGui::RadioButton("remove pair", &tool, 2);
  ImGui::SameLine();
  ImGui::RadioButton("merge", &tool, 3);
  ImGui::SameLine();
  ImGui::RadioButton("split", &tool, 4);
  if (tool != static_cast<int>(sv.tool())) sv.set_tool(static_cast<SceneTool>(tool));  // radio buttons in SceneTool order
  if (two_click_tool(sv.tool()))
    ImGui::TextDisabled(sv.picks().pending ? "now click the second vertex" : "click the first vertex");
  ImGui::TextDisabled("Drag a singularity glyph to move it.");

  const auto& fa = sv.scene().field().analysis;
  for (const auto& s : fa.singularities) {
    ImGui::BulletText("vertex %d: k = %d (index %+.3g)", s.vertex, s.k, double(s.k) / p.N);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("index %d/%d", s.k, p.N);
  }
  ImGui::Text("Poincare-Hopf: sum k = %lld, N chi = %d", fa.sum_k, p.N * sv.scene().input_mesh().euler_characteristic());
  // Generator holonomies: they decide whether the cover is connected.
  for (size_t i = 0; i < fa.holonomy.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    const bool fixed = i < p.holonomy.size() && p.holonomy[i].has_value();
    const glm::vec3 loop_colour = palette_colour(int(i) + 2);  // as the overlay draws the loop
    ImGui::TextColored(ImVec4(loop_colour.x, loop_colour.y, loop_colour.z, 1), "loop %zu: holonomy %d%s", i, fa.holonomy[i], fixed ? "" : " (smoothest)");
    ImGui::SameLine();
    const int h = fa.holonomy[i];
    const std::string loop = "loop " + std::to_string(i);
    // The smoothest field picks its own holonomies: a step continues from it as a designed field.
    const char* why = p.field_mode == FieldMode::smoothest
                          ? "The smoothest field picks its holonomies: this switches to a designed field with the "
                            "same singularities and holonomies, then steps this one."
                          : nullptr;
    if (ImGui::SmallButton("-")) sv.jobs().run([&](Scene& s) { s.set_holonomy(int(i), (h - 1 + p.N) % p.N); });
    note_ui_item(loop + " -");
    if (why && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why);
    ImGui::SameLine();
    if (ImGui::SmallButton("+")) sv.jobs().run([&](Scene& s) { s.set_holonomy(int(i), (h + 1) % p.N); });
    note_ui_item(loop + " +");
    if (why && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why);
    ImGui::SameLine();
    if (ImGui::SmallButton("auto")) sv.jobs().run([&](Scene& s) { s.set_holonomy(int(i), std::nullopt); });
    ImGui::PopID();
  }
}

// The loop round the inflated ramification point (web/scene/loop_trace.h): shown or not, how
// far round it the marker is, and what its shadow has done (measured by the core).
void loop_trace_controls(SceneView& sv) {
  LoopTrace& trace = sv.loop_trace;
  bool on = trace.at().has_value();
  if (ImGui::Checkbox("loop round the point", &on)) trace.set(sv.scene(), on ? std::optional<double>(0.0) : std::nullopt);
  note_ui_item("loop round the point");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A loop on the cover round the ramification point, and its shadow on the base below");
  const RamificationLoop* loop = trace.loop(sv.scene());
  if (!loop) return;
  float at = static_cast<float>(*trace.at());
  if (ImGui::SliderFloat("round", &at, 0, 1)) trace.set(sv.scene(), at);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("How far round the loop the marker has gone (1: closed)");
  ImGui::Text("shadow: %.2f of %.0f turns round the base point", loop_turns_at(*loop, at), loop->turns);
}

// The Laplacian threshold (laplacian only) and the animation: what to inflate and t (a drag
// of t is one undo step). Sliders keep their value while dragged and commit on release.
void realization_controls(SceneView& sv) {
  const SceneParams& p = sv.scene().params();
  static float radii = 0, t = 0;
  if (p.realization == RealizationMode::laplacian) {
    if (!ImGui::IsAnyItemActive()) radii = static_cast<float>(p.connection_threshold);
    ImGui::SliderFloat("threshold", &radii, 0.02f, 1.0f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Vertices farther than this from the cut graph (radii) keep their layer's place");
    if (ImGui::IsItemDeactivatedAfterEdit()) sv.jobs().run([&](Scene& s) { s.set_connection_threshold(radii); });
  }
  int kind = static_cast<int>(p.animation.kind);
  if (ImGui::Combo("inflate", &kind, "nothing\0a ramification point\0a handle\0")) {
    InflationParams next;
    next.kind = static_cast<InflationKind>(kind);
    sv.jobs().run([&](Scene& s) { s.set_animation(next); });
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Inflate the disk round a ramification point onto a hemisphere, or a band round a handle loop "
                      "onto half a torus; a click on the cover chooses which");
  if (p.animation.kind == InflationKind::none) return;
  if (!ImGui::IsAnyItemActive()) t = static_cast<float>(p.animation.t);
  if (ImGui::SliderFloat("t", &t, 0, 1)) sv.jobs().run([&](Scene& s) { s.set_animation_t(t); });
  if (ImGui::IsItemActivated()) sv.scene().begin_gesture();
  if (ImGui::IsItemDeactivated()) sv.scene().end_gesture();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: the cover as placed; 1: inflated");
  if (p.animation.kind == InflationKind::ramification) loop_trace_controls(sv);
}

void layers_section(App& app, SceneView& sv) {
  SceneLayout& layout = sv.layout();
  int arr = static_cast<int>(layout.arrangement);  // the combo lists Arrangement in order
  ImGui::PushItemWidth(140);
  if (ImGui::Combo("Show", &arr, "base | cover\0overlaid\0base only\0cover only\0")) {
    layout.arrangement = static_cast<Arrangement>(arr);
    app.reset_camera();
  }
  LayerLayout& layers = layout.layers;
  // The realization (docs/realization.md): the four modes in kRealizationModeNames' order.
  int mode = static_cast<int>(layers.realization);
  bool changed = false;
  for (const auto& [m, name] : kRealizationModeNames) {
    if (m != kRealizationModeNames[0].value) ImGui::SameLine();
    changed = ImGui::RadioButton(name, &mode, static_cast<int>(m)) || changed;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("colocated: layers where the surface is; stacked: layers apart; laplacian: joined smoothly "
                      "across the cut graph; tubes: docking stations and tubes");
  if (changed) {
    layers.realization = static_cast<RealizationMode>(mode);
    sv.commit_layout();
    app.reset_camera();
  }
  bool by_component = sv.colour_by == CoverColouring::component;
  if (ImGui::Checkbox("colour by component", &by_component))
    sv.colour_by = by_component ? CoverColouring::component : CoverColouring::layer;
  note_ui_item("colour by component");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("One colour per connected component of the cover instead of one per layer");
  realization_controls(sv);
  float explode = static_cast<float>(layers.explode);
  if (ImGui::SliderFloat("explode", &explode, 0, 2)) layers.explode = explode;
  if (ImGui::IsItemDeactivatedAfterEdit()) sv.commit_layout(), app.reset_camera();
  const int N = sv.scene().params().N;
  if (ImGui::TreeNode("Layer transforms")) {
    for (int l = 0; l < std::min(N, 16); ++l) {
      ImGui::PushID(l);
      const glm::vec3 c = palette_colour(l);
      ImGui::TextColored(ImVec4(c.x, c.y, c.z, 1), "layer %d", l);
      if (static_cast<int>(layers.transforms.size()) <= l) layers.transforms.resize(l + 1);
      LayerTransform& t = layers.transforms[l];
      float tr[3] = {float(t.translate[0]), float(t.translate[1]), float(t.translate[2])};
      float rot[3] = {float(t.rotate_deg[0]), float(t.rotate_deg[1]), float(t.rotate_deg[2])};
      float sc = float(t.scale);
      bool done = false;
      if (ImGui::SliderFloat3("move", tr, -3, 3)) t.translate = {tr[0], tr[1], tr[2]};
      done |= ImGui::IsItemDeactivatedAfterEdit();
      if (ImGui::SliderFloat3("turn", rot, -180, 180)) t.rotate_deg = {rot[0], rot[1], rot[2]};
      done |= ImGui::IsItemDeactivatedAfterEdit();
      if (ImGui::SliderFloat("scale", &sc, 0.2f, 3)) t.scale = sc;
      done |= ImGui::IsItemDeactivatedAfterEdit();
      if (done) sv.commit_layout();
      ImGui::PopID();
    }
    ImGui::TreePop();
  }
  if (ImGui::Button("Reset layers")) {
    layers.transforms.clear();
    layers.explode = 0;
    sv.commit_layout();
    app.reset_camera();
  }
  ImGui::PopItemWidth();
}

void cut_edit_section(SceneView& sv) {
  bool editing = sv.tool() == SceneTool::edit_cut;
  if (ImGui::Checkbox("click edits the cut graph", &editing)) sv.set_tool(editing ? SceneTool::edit_cut : SceneTool::fibers);
  note_ui_item("click edits the cut graph");
  if (editing) ImGui::TextDisabled("Click beside a magenta edge to move it across its face,\nor beside the free edge of a face with two.");
  const Scene& s = sv.scene();
  const int edits = static_cast<int>(s.params().cut_edits.size());
  ImGui::Text("%d edit%s; cover chi %d, %d component%s (unchanged by edits)", edits, edits == 1 ? "" : "s",
              s.cover().report.chi_cover, s.cover().report.components, s.cover().report.components == 1 ? "" : "s");
  ImGui::BeginDisabled(edits == 0);
  if (ImGui::SmallButton("undo all cut edits")) sv.jobs().run([](Scene& sc) { sc.clear_cut_edits(); });
  ImGui::EndDisabled();
}

void construction_section(App& app, SceneView& sv, double time_s) {
  cut_edit_section(sv);
  OverlayOptions& o = sv.overlay;
  ImGui::Checkbox("cut graph", &o.cut_graph);
  ImGui::SameLine();
  ImGui::Checkbox("essential", &o.essential);
  ImGui::SameLine();
  ImGui::Checkbox("loops", &o.generators);
  ImGui::SameLine();
  ImGui::Checkbox("glyphs", &o.glyphs);
  ImGui::Checkbox("directions", &o.directions);
  note_ui_item("directions");
  ConstructionView& cv = sv.construction();
  const int last = ConstructionView::num_steps() - 1;
  int step = cv.step < 0 ? last + 1 : cv.step;
  ImGui::PushItemWidth(160);
  if (ImGui::SliderInt("step", &step, 0, last + 1, "")) cv.step = step > last ? -1 : step;
  ImGui::PopItemWidth();
  ImGui::TextUnformatted(cv.step_name().c_str());
  if (ImGui::Button("<")) cv.step = cv.step < 0 ? last : std::max(0, cv.step - 1);
  ImGui::SameLine();
  if (ImGui::Button(g_playing ? "pause" : "play")) {
    g_playing = !g_playing;
    if (g_playing && cv.step < 0) cv.step = 0;
  }
  ImGui::SameLine();
  if (ImGui::Button(">")) cv.step = cv.step < 0 ? -1 : (cv.step >= last ? -1 : cv.step + 1);
  ImGui::SameLine();
  if (ImGui::Button("cover")) cv.step = -1, g_playing = false;
  if (g_playing) {
    if (g_play_last < 0) g_play_last = time_s;
    if (time_s - g_play_last > 0.6) {
      g_play_last = time_s;
      cv.step = cv.step < 0 || cv.step >= last ? -1 : cv.step + 1;
      if (cv.step < 0) g_playing = false;
    }
    app.request_frames(2);
  } else {
    g_play_last = -1;
  }
}
}  // namespace

void draw_scene_panel(App& app) {
  SceneView& sv = app.scene();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const PanelLayout& layout = panel_layout();
  // Bottom-left, growing upwards from the canvas's bottom edge (it opens up on a phone).
  place_panel("Scene", ImVec2(kPanelMargin, size.y - kPanelMargin), ImVec2(0, 1), ImVec2(260, 0), ImVec2(360, size.y));
  ImGui::SetNextWindowCollapsed(layout.compact, layout.cond);
  const bool open = ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  note_ui_item("Scene");
  note_ui_window("Scene");
  if (!open) {
    ImGui::End();
    return;
  }
  if (const SceneJob* job = sv.jobs().job()) {
    ImGui::TextColored(ImVec4(0.8f, 0.4f, 0, 1), "working: %s", job->step_name().c_str());
    ImGui::ProgressBar(static_cast<float>(job->progress()), ImVec2(200, 0));
    note_ui_item("progress");
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel")) sv.jobs().cancel();
  }
  if (!sv.jobs().last_error().empty()) {
    ImGui::PushTextWrapPos(330);
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", sv.jobs().last_error().c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::BeginDisabled(sv.jobs().busy());  // one edit at a time; the view stays live meanwhile
  if (ImGui::CollapsingHeader("Surface")) surface_section(app, sv);
  if (ImGui::CollapsingHeader("Field", ImGuiTreeNodeFlags_DefaultOpen)) field_section(sv);
  if (ImGui::CollapsingHeader("Layers")) layers_section(app, sv);
  const bool tools_open = ImGui::CollapsingHeader("Cover tools");
  note_ui_item("Cover tools");
  if (tools_open) cover_tools_section(sv);
  if (ImGui::CollapsingHeader("Cut graph and construction")) construction_section(app, sv, ImGui::GetTime());
  ImGui::EndDisabled();
  ImGui::End();
}

void draw_hover_tooltip(const SceneView& sv) {
  const std::string text = sv.hover_text();
  if (text.empty()) return;
  ImGui::BeginTooltip();
  ImGui::TextUnformatted(text.c_str());
  ImGui::EndTooltip();
}

namespace {
constexpr const char* kComponentLabel = "##cover components";

// The cover's component count beside the picture: under the first cover layer, on the canvas.
void draw_component_label(App& app) {
  SceneView& sv = app.scene();
  if (!sv.layout().cover_drawn(sv.construction().cover_built())) return;
  const BoundingSphere b = bounding_sphere(sv.scene().cover_base());
  const glm::vec3 centre = glm::vec3(sv.model(1) * glm::vec4(b.centre, 1.0f));
  const glm::vec3 at = app.project(centre - glm::vec3(0.0f, 0.0f, 1.1f * b.radius));
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  // Kept inside the canvas, as every window is, by its size in the last frame.
  const ImGuiWindow* last = ImGui::FindWindowByName(kComponentLabel);
  const ImVec2 half = last ? ImVec2(0.5f * last->Size.x, 0.5f * last->Size.y) : ImVec2(80, 16);
  ImGui::SetNextWindowPos(ImVec2(std::clamp(at.x, half.x, std::max(half.x, size.x - half.x)),
                                 std::clamp(at.y, 0.0f, std::max(0.0f, size.y - 2 * half.y))),
                          ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.7f);
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs |
                                     ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin(kComponentLabel, nullptr, flags)) {
    ImGui::TextUnformatted(sv.component_label().c_str());
    note_ui_item("cover components");
  }
  ImGui::End();
}
}  // namespace

void draw_scene_panels(App& app) {
  draw_topology_panel(app.scene());
  draw_scene_panel(app);
  draw_component_label(app);
}

}  // namespace bcs::web
