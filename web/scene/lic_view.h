#pragma once
// The app's line integral convolution view: the user's LIC settings (bridge `setLic`, the
// View panel), the field it shows and its GPU buffers, and the pass. Until the app shows a
// Scene, the field is built by core from the current mesh: along the parallels or meridians
// around the up (z) axis (core/field/axis_field.h) or the smoothest N-RoSy; show_field()
// takes any other (a Scene's base field, or a cover with the directions it carries, N = 1).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/enum_names.h"
#include "core/mesh/surface_mesh.h"
#include "web/render/lic_mesh.h"
#include "web/render/lic_pass.h"

namespace bcs::web {

// The built-in fields (until the app shows a Scene): about the up (z) axis, or the smoothest.
enum class LicField { parallels, meridians, smoothest };
inline constexpr EnumName<LicField> kLicFieldNames[] = {
    {LicField::parallels, "parallels"}, {LicField::meridians, "meridians"}, {LicField::smoothest, "smoothest"}};

struct LicSettings {
  bool on = false;
  bool animate = true;
  float speed = 20;      // CSS pixels per second along the streamlines
  float length = 16;     // streamline half-length, CSS pixels
  float contrast = 3;
  LicField field = LicField::parallels;
  int N = 1;
};

class LicView {
 public:
  LicSettings& settings() { return settings_; }
  bool on() const { return settings_.on; }
  // The bridge's setLic({on, animate, speed, length, contrast, field, N, phase}); every key
  // is optional (phase: the kernel's phase in periods, to show a chosen frame when paused).
  // Throws bcs::Error (one line) for a bad value; then nothing changes. `scene_N` > 0: a
  // Scene is shown, with that N, and LIC shows its fields: `field` and `N` (the bare shell's
  // demo fields) are refused then.
  nlohmann::json apply(const nlohmann::json& args, int scene_N);
  // For App::state(); in a scene (scene_N > 0) field "scene" and the scene's N.
  nlohmann::json facts(int scene_N) const;

  bool animating() const { return settings_.on && settings_.animate; }  // keep drawing frames
  void mesh_changed() { built_ = {}; }  // the built-in field is rebuilt on the next draw
  // Layers drawing `drawn` get this field (per face of `mesh`, which `drawn` was uploaded
  // from; N = 1 for a cover's lifted field) instead of the built-in one: e.g. a Scene's base
  // with its N-RoSy and its cover with the directions its faces carry. Layers whose mesh has
  // neither (another mesh) are drawn shaded, without streaks. Throws as LicMesh does.
  void show_field(const GpuMesh* drawn, const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N);
  void clear_fields() { fields_.clear(); }
  // The WebGL context was lost: its buffers, fields and pass are dropped (made again on the
  // next draw, the scene's fields handed in again); the settings and phase are kept.
  void graphics_lost() { built_ = {}; gpu_.reset(); fields_.clear(); pass_.reset(); }
  // A field that cannot be built: LIC turns off and `reason` (one line) is shown on the page
  // and kept in facts(), as for the built-in field in draw().
  void fail(const std::string& reason);

  // Draws `layers` (their transforms and colours) with the LIC of the field on `mesh`; the
  // caller cleared framebuffer 0. Returns false, drawing nothing, when the field cannot be
  // built: then LIC is turned off and the reason shown on the page (and kept in facts()).
  // `mesh` is what layers drawing `mesh_gpu` show (the built-in field is built on it); null in
  // a scene, whose fields come from show_field.
  bool draw(const SurfaceMesh* mesh, const GpuMesh* mesh_gpu, const std::vector<SurfaceLayer>& layers, const FrameView& view,
            const SurfaceStyle& style, double time_s);

 private:
  struct Built {
    LicField field = LicField::parallels;
    int N = 0;  // 0: nothing built
  };
  void build(const SurfaceMesh& mesh);

  LicSettings settings_;
  Built built_;
  std::unique_ptr<LicMesh> gpu_;  // the built-in field on the app's current mesh
  std::map<const GpuMesh*, std::unique_ptr<LicMesh>> fields_;  // from show_field
  std::unique_ptr<LicPass> pass_;
  std::string error_;
  float phase_ = 0;
  double last_time_ = -1;
};

// The LIC controls, appended to the ImGui "View" window (call after draw_view_panel). In a
// scene (scene_N > 0) they name the field shown, the scene's, instead of offering demo fields.
void draw_lic_controls(LicSettings& settings, int scene_N);

}  // namespace bcs::web
