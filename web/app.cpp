#include "web/app.h"

#include <GLES3/gl3.h>

#include <exception>

#include "core/common/error.h"
#include "web/builtin_meshes.h"
#include "web/page_hooks.h"

namespace bcs::web {

namespace {
std::unique_ptr<App> g_app;
}

App* app() { return g_app.get(); }
void set_app(std::unique_ptr<App> a) { g_app = std::move(a); }

App::App(const char* canvas_selector)
    : gl_(canvas_selector), ui_(gl_.size().pixel_ratio), input_(ui_, camera_) {
  input_.on_reset = [this] { reset_camera(); };
  set_mesh("torus", default_face_count("torus"));
  reset_camera();
}

void App::set_mesh(const std::string& name, int target_faces) {
  // Build everything first: a failure leaves the current scene as it was.
  SurfaceMesh mesh = SurfaceMesh::from_soup(make_builtin_mesh(name, target_faces));
  auto gpu = std::make_unique<GpuMesh>(mesh);
  const bool same_kind = name == mesh_name_;
  mesh_ = std::move(mesh);
  gpu_mesh_ = std::move(gpu);
  mesh_name_ = name;
  mesh_faces_ = target_faces;
  if (!same_kind) reset_camera();
  request_frames(2);
}

void App::reset_camera() {
  camera_ = framed_camera(gpu_mesh_ ? gpu_mesh_->bounds() : BoundingSphere{}, options_.up);
  request_frames(2);
}

void App::request_frames(int n) { pending_frames_ = std::max(pending_frames_, n); }

void App::report_error(const std::string& message) {
  last_error_ = message;
  notify_error(message);
}

MeshFacts App::facts() const {
  return {mesh_name_, mesh_.num_vertices(), mesh_.num_edges(), mesh_.num_faces(), mesh_.euler_characteristic()};
}

glm::vec3 App::project(const glm::vec3& world) const {
  const CanvasSize& s = gl_.size();
  const BoundingSphere scene = gpu_mesh_ ? gpu_mesh_->bounds() : BoundingSphere{};
  const glm::vec4 clip = camera_projection(camera_, s.css_width / s.css_height, scene) * camera_view(camera_) *
                         glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * s.css_width, (0.5f - ndc.y * 0.5f) * s.css_height,
          clip.w > 0 ? ndc.z * 0.5f + 0.5f : 2.0f};
}

nlohmann::json App::state() const {
  const MeshFacts f = facts();
  const CanvasSize& s = gl_.size();
  const glm::vec3 eye = camera_eye(camera_);
  return {
      {"mesh", f.name},
      {"V", f.vertices},
      {"E", f.edges},
      {"F", f.faces},
      {"chi", f.euler_characteristic},
      {"frames", frames_},
      {"wireframe", options_.wireframe},
      {"panelsVisible", options_.show_panels},
      {"background", {options_.background.x, options_.background.y, options_.background.z}},
      {"surfaceColor", {options_.surface_colour.x, options_.surface_colour.y, options_.surface_colour.z}},
      {"camera",
       {{"yaw", glm::degrees(camera_.yaw)},
        {"pitch", glm::degrees(camera_.pitch)},
        {"distance", camera_.distance},
        {"target", {camera_.target.x, camera_.target.y, camera_.target.z}},
        {"eye", {eye.x, eye.y, eye.z}},
        {"up", camera_.up == UpAxis::z ? "z" : "y"}}},
      {"canvas",
       {{"width", s.width}, {"height", s.height}, {"cssWidth", s.css_width}, {"cssHeight", s.css_height},
        {"pixelRatio", s.pixel_ratio}}},
      {"gl",
       {{"version", gl_.version()},
        {"renderer", gl_.renderer()},
        {"floatRenderTargets", gl_.float_render_targets()},
        {"floatBlending", gl_.float_blending()}}},
      {"error", last_error_},
  };
}

void App::apply(const ViewPanelEdits& e) {
  try {
    if (e.mesh) set_mesh(*e.mesh, default_face_count(*e.mesh));
    if (e.faces) set_mesh(mesh_name_, *e.faces);
  } catch (const std::exception& ex) {
    report_error(ex.what());
  }
  if (e.reset_camera || e.up_changed) reset_camera();
}

void App::tick(double time_ms) {
  const CanvasSize before = gl_.size();
  if (!(gl_.sync_size() == before)) request_frames(2);
  if (pending_frames_ <= 0) return;
  --pending_frames_;
  draw_frame(time_ms / 1000.0);
}

void App::draw_frame(double time_s) {
  const CanvasSize& s = gl_.size();
  input_.viewport_height = s.css_height;
  // UI first: its edits (a checkbox, a new mesh) show in this very frame.
  const bool more_input = ui_.new_frame(s.css_width, s.css_height, s.pixel_ratio, time_s);
  if (options_.show_panels) apply(draw_view_panel(options_, facts(), mesh_faces_, ""));

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, s.width, s.height);
  glClearColor(options_.background.x, options_.background.y, options_.background.z, 1.0f);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  FrameView view;
  view.view = camera_view(camera_);
  view.proj = camera_projection(camera_, s.css_width / s.css_height, gpu_mesh_->bounds());
  view.up_view = glm::normalize(glm::mat3(view.view) * up_vector(camera_.up));
  view.width = s.width;
  view.height = s.height;
  view.pixel_ratio = s.pixel_ratio;
  SurfaceLayer base;
  base.mesh = gpu_mesh_.get();
  base.colour = options_.surface_colour;
  SurfaceStyle style;
  style.wireframe = options_.wireframe;
  style.wire_width = options_.wire_width;
  opaque_.draw({base}, view, style);

  ui_.render();
  if (more_input) request_frames(1);
  ++frames_;
  notify_frame_drawn(frames_);
}

}  // namespace bcs::web
