#pragma once
// The running app: the scene (SceneView) or the bare shell's surface, the view, the camera,
// the render passes and the ImGui layer. One instance lives for the page (web/platform/main.cpp); the bridge
// (web/platform/bridge.cpp) and the input router reach it through app().
// Frames are drawn on demand: an edit or input calls request_frames, and the browser's
// animation callback (tick) draws only while frames are pending, so an idle page costs
// nothing (laptops on battery, many embedded instances in one lesson page).
#include <memory>
#include <optional>
#include <vector>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/mesh/surface_mesh.h"
#include "web/platform/gl_context.h"
#include "web/platform/imgui_layer.h"
#include "web/platform/input_router.h"
#include "web/render/blend_pass.h"
#include "web/render/camera.h"
#include "web/render/gpu_mesh.h"
#include "web/render/opaque_pass.h"
#include "web/render/peel_pass.h"
#include "web/render/pick_pass.h"
#include "web/scene/lic_view.h"
#include "web/scene/scene_view.h"
#include "web/ui/view_area.h"
#include "web/ui/view_options.h"
#include "web/ui/view_panel.h"

namespace bcs::web {

// One drawn copy of the bare shell's surface (?shell=1, setLayers). With no specs the surface
// is drawn once in the surface colour; several specs are placed by translate + uniform scale
// and coloured from the layer palette unless given. The scene draws its own layers.
struct LayerSpec {
  glm::vec3 translate{0.0f};
  float scale = 1.0f;
  std::optional<glm::vec3> colour;  // sRGB
  float opacity = 1.0f;             // times ViewOptions::opacity
};

struct PickResult {
  PickHit hit;
  glm::vec3 point{0.0f};  // world position of the picked point on the face
};

class App {
 public:
  explicit App(const char* canvas_selector);  // throws bcs::Error without WebGL2

  void tick(double time_ms);  // one browser animation frame

  // Facts for the bridge: mesh name, V, E, F, chi, frames, camera, canvas, renderer.
  nlohmann::json state() const;
  // Replaces the surface by a built-in one; on error (thrown) the scene is unchanged.
  void set_mesh(const std::string& name, int target_faces);
  void reset_camera();
  // Replaces the drawn layers (empty: the surface once).
  void set_layers(std::vector<LayerSpec> layers);
  // What is under canvas CSS pixel (x, y); with `focus` the camera then orbits around it.
  std::optional<PickResult> pick(float x, float y, bool focus);
  // Turns the camera (eye kept) towards a world point: the double-click's re-centring.
  void centre_on(const glm::vec3& point);
  // What is under (x, y), with no effect on the scene or camera.
  std::optional<PickResult> surface_hit(float x, float y);
  // The mouse rests at (x, y) with no button pressed: the scene's hover is updated on the
  // next frame (one pick per frame however fast it moves); end_hover when it leaves.
  void request_hover(float x, float y);
  void end_hover();
  // Canvas CSS pixel position of a world point (y down), and its depth in [0,1] (>1 behind).
  glm::vec3 project(const glm::vec3& world) const;
  // The inverse: the world point at CSS pixel (x, y) and depth `depth` (as project gives it).
  // A fixed depth is a plane parallel to the screen (what dragging a part moves in).
  glm::vec3 unproject(float x, float y, float depth) const;
  glm::mat4 view_projection() const;  // world to clip space, as drawn
  glm::vec2 canvas_css_size() const;
  // An ImGui window is drawn at CSS pixel (x, y): a press there is the panel's.
  bool over_panel(float x, float y) const { return options_.show_panels && ui_.window_at(x, y); }
  // Where the picture goes: the part of the canvas no panel covered in the last frame
  // (web/ui/view_area.h), as a rectangle and as the placement of the framed picture.
  const ScreenRect& view_area() const { return view_area_; }
  const PictureArea& picture_area() const { return picture_; }
  void request_frames(int n);
  // Draws the frames still owed to queued input now (a few at most), so a page handler can
  // see at once what a tap did: a soft keyboard opens only inside the tap's own handler.
  void flush_input();
  // The ImGui field being edited, for the page's soft keyboard (ImGuiLayer::text_entry), and
  // text typed there (UTF-8) as the field's characters.
  std::string text_entry() const { return ui_.text_entry(); }
  void type_text(const std::string& utf8);
  // Shows `message` on the page and keeps it as state().error.
  void report_error(const std::string& message);
  // The browser took the WebGL context away (a GPU reset, too many contexts, a test's
  // WEBGL_lose_context): nothing is drawn until graphics_restored(), which makes every GPU
  // resource again from what the app keeps (the scene, camera, view and LIC settings).
  // state().gl.lost and .restores report it.
  void graphics_lost();
  void graphics_restored();

  ViewOptions& options() { return options_; }
  OrbitCamera& camera() { return camera_; }
  InputRouter& input() { return input_; }
  // The scene view, made on first use: its default scene is computed then (after the first
  // frame on the app page), not while the page waits for its first picture.
  SceneView& scene() const;
  bool scene_visible() const { return scene_ && scene_->visible(); }
  int scene_n() const { return scene_visible() ? scene_->scene().params().N : 0; }  // 0: the bare shell
  LicView& lic() { return lic_; }

 private:
  void draw_frame(double time_s);
  void update_hover();
  void apply(const ViewPanelEdits& edits);
  MeshFacts facts() const;
  FrameView frame_view() const;
  glm::mat4 projection() const;  // the camera's, placed in the view area
  // After the panels of this frame were drawn: the view area, and the picture placed in it
  // again when the area changed or the camera was reset (not as the user orbits or zooms).
  void update_view_area();
  // The canvas box (CSS pixels) holding the drawn surfaces' bounding spheres as the camera
  // frames them on the whole canvas (the picture not yet placed).
  void picture_bounds(glm::vec2& lo, glm::vec2& hi) const;
  BoundingSphere scene_bounds() const;  // of every drawn layer
  std::vector<SurfaceLayer> surface_layers() const;

  GlContext gl_;
  ImGuiLayer ui_;
  OpaquePass opaque_;
  PeelPass peel_;
  BlendPass blend_;
  PickPass pick_;
  OverlayPass overlay_;
  mutable std::unique_ptr<SceneView> scene_;  // drawn when visible
  LicView lic_;  // line integral convolution of the field (replaces the surface pass when on)
  std::vector<LayerSpec> layer_specs_;
  std::optional<PickResult> picked_;
  std::optional<glm::vec2> hover_at_;
  ViewOptions options_;
  OrbitCamera camera_;
  ScreenRect view_area_;
  PictureArea picture_;
  bool reframe_ = true;  // place the picture again on the next frame
  InputRouter input_;

  std::string mesh_name_;
  int mesh_faces_ = 0;  // the requested resolution
  SurfaceMesh mesh_;
  std::unique_ptr<GpuMesh> gpu_mesh_;

  int frames_ = 0;
  int pending_frames_ = 0;
  bool graphics_lost_ = false;
  int restores_ = 0;
  std::string last_error_;
};

App* app();  // nullptr until web/platform/main.cpp created it (or when creating it failed)
void set_app(std::unique_ptr<App> a);

}  // namespace bcs::web
