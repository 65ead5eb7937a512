#include "web/scene/lic_view.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/common/error.h"
#include "core/field/axis_field.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "imgui.h"
#include "web/platform/page_hooks.h"
#include "web/platform/ui_items.h"

namespace bcs::web {

namespace {
float number_in(const nlohmann::json& args, const char* key, float value, float lo, float hi) {
  if (!args.contains(key)) return value;
  if (!args[key].is_number()) throw Error(std::string("setLic: '") + key + "' must be a number");
  const float v = args[key].get<float>();
  if (!(v >= lo && v <= hi))
    throw Error(std::string("setLic: '") + key + "' must be between " + std::to_string(lo) + " and " +
                std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

float period_of(const LicSettings& s) { return std::max(0.5f * s.length, 2.0f); }
}  // namespace

nlohmann::json LicView::apply(const nlohmann::json& args, int scene_N) {
  if (scene_N > 0 && (args.contains("field") || args.contains("N")))
    throw Error("setLic: in the scene, LIC shows the scene's field (N = " + std::to_string(scene_N) +
                " on the base, its lift on the cover); 'field' and 'N' choose demo fields of the bare shell");
  LicSettings s = settings_;  // all or nothing
  for (const char* key : {"on", "animate"})
    if (args.contains(key)) {
      if (!args[key].is_boolean()) throw Error(std::string("setLic: '") + key + "' must be true or false");
      (std::string(key) == "on" ? s.on : s.animate) = args[key].get<bool>();
    }
  s.speed = number_in(args, "speed", s.speed, -1000, 1000);
  s.length = number_in(args, "length", s.length, 2, 64);
  s.contrast = number_in(args, "contrast", s.contrast, 0, 20);
  const float phase = number_in(args, "phase", phase_, -1e6f, 1e6f);
  if (args.contains("N")) {
    if (!args["N"].is_number_integer()) throw Error("setLic: 'N' must be an integer");
    s.N = args["N"].get<int>();
    if (s.N < 1 || s.N > kMaxLicN)
      throw Error("setLic: N must be between 1 and " + std::to_string(kMaxLicN) + ", got " + std::to_string(s.N));
  }
  if (args.contains("field")) {
    const std::optional<LicField> f = args["field"].is_string() ? find_enum(kLicFieldNames, args["field"].get<std::string>())
                                                                 : std::nullopt;
    if (!f) throw Error("setLic: field must be " + enum_choices(kLicFieldNames, "'"));
    s.field = *f;
  }
  settings_ = s;
  phase_ = phase - std::floor(phase);
  if (s.on) error_.clear();
  return facts(scene_N);
}

nlohmann::json LicView::facts(int scene_N) const {
  return {{"on", settings_.on},
          {"animate", settings_.animate},
          {"speed", settings_.speed},
          {"length", settings_.length},
          {"contrast", settings_.contrast},
          {"field", scene_N > 0 ? "scene" : enum_name(kLicFieldNames, settings_.field)},
          {"N", scene_N > 0 ? scene_N : settings_.N},
          {"shownFields", static_cast<int>(fields_.size())},
          {"phase", phase_},
          {"error", error_}};
}

void LicView::show_field(const GpuMesh* drawn, const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors,
                         int N) {
  fields_[drawn] = std::make_unique<LicMesh>(mesh, face_vectors, N);
}

void LicView::fail(const std::string& reason) {
  settings_.on = false;
  error_ = reason;
  notify_error(error_);
}

void LicView::build(const SurfaceMesh& mesh) {
  if (built_.field == settings_.field && built_.N == settings_.N) return;
  const FaceFrames frames = face_frames(mesh);
  RosyField field;
  if (settings_.field == LicField::smoothest) {
    field = smoothest_field(mesh, frames, edge_transport(mesh, frames), settings_.N);
  } else {
    // About the up axis through the mesh's centre.
    const glm::vec3 c = bounding_sphere(mesh).centre;
    field = axis_field(mesh, frames, settings_.field == LicField::parallels ? AxisFieldKind::parallels : AxisFieldKind::meridians,
                       settings_.N, Vec3(0, 0, 1), Vec3(c.x, c.y, c.z));
  }
  gpu_ = std::make_unique<LicMesh>(mesh, rosy_vectors(frames, field), field.N);
  built_ = {settings_.field, settings_.N};
}

bool LicView::draw(const SurfaceMesh* mesh, const GpuMesh* mesh_gpu, const std::vector<SurfaceLayer>& layers, const FrameView& view,
                   const SurfaceStyle& style, double time_s) {
  try {
    if (!pass_) pass_ = std::make_unique<LicPass>();
    if (mesh) build(*mesh);
  } catch (const std::exception& e) {
    fail(e.what());
    return false;
  }
  if (settings_.animate && last_time_ >= 0) {
    const double dt = std::clamp(time_s - last_time_, 0.0, 0.25);  // no jump after a pause
    phase_ = static_cast<float>(std::fmod(phase_ + dt * settings_.speed / period_of(settings_) + 1.0, 1.0));
  }
  last_time_ = time_s;
  std::vector<LicLayer> lic_layers;
  for (const auto& l : layers) {
    const auto it = fields_.find(l.mesh);
    const LicMesh* field = it != fields_.end() ? it->second.get() : l.mesh == mesh_gpu ? gpu_.get() : nullptr;
    if (field && l.mesh && field->num_faces() != l.mesh->num_faces()) field = nullptr;  // a stale entry
    lic_layers.push_back({field, l.mesh, l.model, l.colour});
  }
  LicParams p;
  p.half_length = settings_.length;
  p.period = period_of(settings_);
  p.phase = phase_;
  p.contrast = settings_.contrast;
  pass_->draw(lic_layers, view, style, p);
  if (!settings_.animate) last_time_ = -1;
  return true;
}

void draw_lic_controls(LicSettings& s, int scene_N) {
  // Begin on an existing window appends to it (Dear ImGui): these controls join "View".
  if (!ImGui::Begin("View")) {
    ImGui::End();
    return;
  }
  ImGui::Separator();
  ImGui::Checkbox("Flow (LIC)", &s.on);
  note_ui_item("Flow (LIC)");
  if (s.on) {
    ImGui::SameLine();
    ImGui::Checkbox("Animate", &s.animate);
    note_ui_item("LIC animate");
    ImGui::PushItemWidth(130);
    if (scene_N > 0) {
      ImGui::TextWrapped("Field: the scene's %d-RoSy on the base, its lift (one direction) on the cover.", scene_N);
      note_ui_item("LIC scene field");
    } else {
      int field = static_cast<int>(s.field);  // the combo lists LicField in order
      if (ImGui::Combo("Field", &field, "Parallels (z)\0Meridians (z)\0Smoothest\0")) s.field = static_cast<LicField>(field);
      note_ui_item("LIC field");
      int n = s.N;
      if (ImGui::InputInt("N", &n)) s.N = std::clamp(n, 1, kMaxLicN);
      note_ui_item("LIC N");
    }
    ImGui::SliderFloat("Speed", &s.speed, -100.0f, 100.0f, "%.0f px/s");
    ImGui::SliderFloat("Length", &s.length, 2.0f, 64.0f, "%.0f px");
    ImGui::SliderFloat("Contrast", &s.contrast, 0.0f, 8.0f, "%.1f");
    ImGui::PopItemWidth();
  }
  ImGui::End();
}

}  // namespace bcs::web
