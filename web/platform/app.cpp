#include "web/platform/app.h"

#include <GLES3/gl3.h>
#include <emscripten.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include <glm/gtc/matrix_transform.hpp>

#include "core/common/error.h"
#include "imgui_internal.h"
#include "web/platform/builtin_meshes.h"
#include "web/platform/error_text.h"
#include "web/platform/memory_facts.h"
#include "web/platform/page_hooks.h"
#include "web/platform/scene_commands.h"
#include "web/platform/ui_items.h"
#include "web/render/palette.h"
#include "web/scene/scene_state.h"
#include "web/ui/panel_layout.h"
#include "web/ui/scene_panels.h"

namespace bcs::web {

namespace {
std::unique_ptr<App> g_app;
}

App* app() { return g_app.get(); }
void set_app(std::unique_ptr<App> a) { g_app = std::move(a); }

App::App(const char* canvas_selector)
    : gl_(canvas_selector),
      ui_(gl_.size().pixel_ratio),
      peel_(gl_.float_render_targets(), gl_.float_blending()),
      input_(ui_, camera_) {
  input_.on_reset = [this] { reset_camera(); };
  input_.on_click = [this](float x, float y) { pick(x, y, false); };  // a fiber keeps the camera
  input_.on_double_click = [this](float x, float y) {
    if (const auto hit = surface_hit(x, y)) centre_on(hit->point), request_frames(2);
  };
  set_mesh("torus", default_face_count("torus"));
  reset_camera();
  update_view_area();  // the whole canvas until panels are drawn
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
  picked_.reset();  // face ids belong to the old mesh
  lic_.mesh_changed();
  if (!same_kind) reset_camera();
  request_frames(2);
}

void App::reset_camera() {
  camera_ = framed_camera(scene_bounds(), options_.up);
  reframe_ = true;
  request_frames(2);
}

void App::set_layers(std::vector<LayerSpec> layers) {
  layer_specs_ = std::move(layers);
  picked_.reset();
  reset_camera();  // the layers' extent is the new scene
}

std::vector<SurfaceLayer> App::surface_layers() const {
  if (scene_visible())
    return scene_->layers(options_.mode != SurfaceMode::opaque, options_.opacity);
  std::vector<SurfaceLayer> out;
  const bool translucent = options_.mode != SurfaceMode::opaque;
  if (layer_specs_.empty()) {
    SurfaceLayer l;
    l.mesh = gpu_mesh_.get();
    l.colour = options_.surface_colour;
    l.opacity = translucent ? options_.opacity : 1.0f;
    if (picked_ && picked_->hit.layer == l.id) l.highlight_face = picked_->hit.face;
    out.push_back(l);
    return out;
  }
  for (size_t i = 0; i < layer_specs_.size(); ++i) {
    const LayerSpec& spec = layer_specs_[i];
    SurfaceLayer l;
    l.mesh = gpu_mesh_.get();
    l.id = static_cast<int>(i);
    l.model = glm::scale(glm::translate(glm::mat4(1.0f), spec.translate), glm::vec3(spec.scale));
    l.colour = spec.colour.value_or(palette_colour(static_cast<int>(i)));
    l.opacity = translucent ? std::clamp(options_.opacity * spec.opacity, 0.0f, 1.0f) : 1.0f;
    if (picked_ && picked_->hit.layer == l.id) l.highlight_face = picked_->hit.face;
    out.push_back(l);
  }
  return out;
}

FrameView App::frame_view() const {
  const CanvasSize& s = gl_.size();
  FrameView view;
  view.view = camera_view(camera_);
  view.proj = projection();
  view.up_view = glm::normalize(glm::mat3(view.view) * up_vector(camera_.up));
  view.width = s.width;
  view.height = s.height;
  view.pixel_ratio = s.pixel_ratio;
  return view;
}

std::optional<PickResult> App::pick(float x, float y, bool focus) {
  const std::optional<PickResult> hit = surface_hit(x, y);
  if (!hit) return std::nullopt;
  const PickResult r = *hit;
  picked_ = r;
  if (scene_visible() && scene_->on_pick(r.hit.layer, r.hit.face, r.point)) focus = false;
  if (focus) centre_on(r.point);
  request_frames(2);
  return r;
}

void App::centre_on(const glm::vec3& point) {
  // Keep the eye where it is and turn it towards the point.
  const glm::vec3 eye = camera_eye(camera_);
  camera_.target = point;
  camera_.distance = std::max(glm::length(eye - point), 1e-4f);
  const glm::vec3 d = (eye - point) / camera_.distance;
  const glm::vec3 up = up_vector(camera_.up);
  camera_.pitch = std::asin(std::clamp(glm::dot(d, up), -1.0f, 1.0f));
  const glm::vec3 e0 = camera_.up == UpAxis::z ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 e1 = camera_.up == UpAxis::z ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  camera_.yaw = std::atan2(glm::dot(d, e1), glm::dot(d, e0));
}

void App::request_hover(float x, float y) {
  hover_at_ = glm::vec2(x, y);
  request_frames(1);
}

void App::end_hover() {
  hover_at_.reset();
  if (scene_) scene_->clear_hover();
  request_frames(2);
}

void App::update_hover() {
  // One pick per frame at most, however fast the pointer moves.
  const glm::vec2 at = *hover_at_;
  hover_at_.reset();
  if (options_.show_panels && ui_.window_at(at.x, at.y)) {  // over a panel: nothing in the scene is hovered
    if (scene().picks().hover) scene().clear_hover(), request_frames(2);
    return;
  }
  const int vertex = scene().overlay.glyphs ? singularity_under(*this, at.x, at.y) : -1;
  const int lift = scene().overlay.glyphs && vertex < 0 ? ramification_under(*this, at.x, at.y) : -1;
  const std::optional<PickResult> hit = vertex >= 0 || lift >= 0 ? std::nullopt : surface_hit(at.x, at.y);
  if (scene().on_hover(vertex, hit ? hit->hit.layer : -1, hit ? hit->hit.face : -1, hit ? hit->point : glm::vec3(0.0f), lift))
    request_frames(2);
}

std::optional<PickResult> App::surface_hit(float x, float y) {
  const FrameView view = frame_view();
  const std::vector<SurfaceLayer> layers = surface_layers();
  const PickHit hit = pick_.pick(layers, view, static_cast<int>(x * view.pixel_ratio), static_cast<int>(y * view.pixel_ratio));
  const auto scene_tri = scene_visible() ? scene_->world_triangle(hit.layer, hit.face) : std::nullopt;
  if (scene_visible() ? !scene_tri : (hit.face < 0 || hit.face >= mesh_.num_faces())) return std::nullopt;
  glm::mat4 model(1.0f);
  for (const auto& l : layers)
    if (l.id == hit.layer) model = l.model;
  // The exact point: the pixel's viewing ray meets the picked triangle's plane.
  glm::vec3 corner[3];
  for (int c = 0; c < 3; ++c) {
    const Vec3& p = scene_tri ? Vec3::Zero().eval() : mesh_.position(mesh_.triangle(hit.face)[c]);
    corner[c] = scene_tri ? (*scene_tri)[c] : glm::vec3(model * glm::vec4(p.x(), p.y(), p.z(), 1.0f));
  }
  const CanvasSize& s = gl_.size();
  const glm::mat4 inv = glm::inverse(view.proj * view.view);
  const glm::vec2 ndc(2.0f * x / s.css_width - 1.0f, 1.0f - 2.0f * y / s.css_height);
  const glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
  const glm::vec3 n = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
  const float denom = glm::dot(n, dir);
  PickResult r{hit, (corner[0] + corner[1] + corner[2]) / 3.0f};
  if (std::abs(denom) > 1e-12f) r.point = origin + dir * (glm::dot(n, corner[0] - origin) / denom);
  return r;
}

void App::request_frames(int n) { pending_frames_ = std::max(pending_frames_, n); }

void App::flush_input() {
  for (int i = 0; i < 8 && ui_.input_queued(); ++i) draw_frame(emscripten_get_now() / 1000.0);
}

void App::type_text(const std::string& utf8) {
  for (size_t i = 0; i < utf8.size();) {
    unsigned c = 0;
    const int n = ImTextCharFromUtf8(&c, utf8.c_str() + i, utf8.c_str() + utf8.size());
    if (n <= 0) break;
    i += static_cast<size_t>(n);
    ui_.text(c);
  }
  request_frames(3);
}

SceneView& App::scene() const {
  if (scene_) return *scene_;
  App* self = const_cast<App*>(this);  // made once, on first use: only the cache changes
  SceneJobs::Listener listener;
  listener.error = [self](const std::string& message, const std::string& repair_label) {
    self->last_error_ = message;
    notify_error(message, repair_label);
  };
  listener.done = [](const std::string& note) {
    notify_edit_done();
    if (!note.empty()) notify_note(note);
  };
  scene_ = std::make_unique<SceneView>(std::move(listener));
  // The device's budget for covers (public/js/memory_budget.js: ?memory=MB or the device's
  // class); the default scene above is far below any.
  if (const double mb = page_number_option("memoryMB", 0); mb > 0)
    scene_->scene().set_memory_budget({static_cast<std::int64_t>(mb * 1048576.0), memory_in_use});
  notify_mark("bcs-scene-computed");  // the default scene (for the first-frame test and benchmark)
  return *scene_;
}

void App::report_error(const std::string& message) {
  last_error_ = message;
  notify_error(message);
}

MeshFacts App::facts() const {
  return {mesh_name_, mesh_.num_vertices(), mesh_.num_edges(), mesh_.num_faces(), mesh_.euler_characteristic()};
}

glm::mat4 App::projection() const {
  const CanvasSize& s = gl_.size();
  return picture_area_matrix(picture_, glm::vec2(s.css_width, s.css_height)) *
         camera_projection(camera_, s.css_width / s.css_height, scene_bounds());
}

void App::update_view_area() {
  const CanvasSize& s = gl_.size();
  const ImVec2 canvas(s.css_width, s.css_height);
  const ScreenRect free = free_view_area(canvas, options_.show_panels ? panel_rects() : std::vector<ScreenRect>{});
  const bool moved = free.x != view_area_.x || free.y != view_area_.y || free.w != view_area_.w || free.h != view_area_.h;
  if (moved || reframe_) {
    glm::vec2 lo, hi;
    picture_bounds(lo, hi);
    picture_ = place_picture(free, canvas, lo, hi);
    reframe_ = false;
    request_frames(2);  // windows settle over a frame or two after they open or fold
  }
  view_area_ = free;
  input_.viewport_height = s.css_height * picture_.scale;  // a pan follows the pointer at this scale
}

void App::picture_bounds(glm::vec2& lo, glm::vec2& hi) const {
  const CanvasSize& s = gl_.size();
  const glm::vec2 canvas(s.css_width, s.css_height);
  const glm::mat4 clip = camera_projection(camera_, s.css_width / s.css_height, scene_bounds()) * camera_view(camera_);
  const glm::vec3 eye = camera_eye(camera_);
  lo = glm::vec2(1e30f), hi = glm::vec2(-1e30f);
  auto add = [&](const glm::vec3& p) {
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    if (c.w <= 1e-6f) return;
    const glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * canvas.x, (0.5f - c.y / c.w * 0.5f) * canvas.y);
    lo = glm::min(lo, px), hi = glm::max(hi, px);
  };
  for (const SurfaceLayer& l : surface_layers()) {
    const BoundingSphere b = l.mesh->bounds();
    const glm::vec3 c = glm::vec3(l.model * glm::vec4(b.centre, 1.0f));
    const float r = b.radius * glm::length(glm::vec3(l.model[0]));
    const glm::vec3 to = c - eye;
    const float d = glm::length(to);
    if (d <= r * 1.001f) {  // the eye is inside: the sphere covers the canvas
      lo = glm::vec2(0.0f), hi = canvas;
      return;
    }
    // The sphere's outline seen from the eye: a circle across the line of sight (96 points,
    // whose polygon the 1 px below covers for the circle between them).
    const glm::vec3 n = to / d;
    const glm::vec3 centre = eye + to * (1.0f - r * r / (d * d));
    const float rho = r * std::sqrt(1.0f - r * r / (d * d));
    const glm::vec3 u = glm::normalize(glm::cross(n, std::abs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0)));
    const glm::vec3 v = glm::cross(n, u);
    for (int i = 0; i < 96; ++i) {
      const float t = 2.0f * float(M_PI) * float(i) / 96.0f;
      add(centre + rho * (std::cos(t) * u + std::sin(t) * v));
    }
  }
  if (lo.x > hi.x) lo = glm::vec2(0.0f), hi = canvas;  // nothing drawn
  lo -= 1.0f, hi += 1.0f;
}

glm::vec2 App::canvas_css_size() const { return {gl_.size().css_width, gl_.size().css_height}; }

// The picture as drawn, framed into the view area (projection()), so that a drag or a
// stroke unprojects through the same placement the pixels have.
glm::mat4 App::view_projection() const { return projection() * camera_view(camera_); }

glm::vec3 App::unproject(float x, float y, float depth) const {
  const CanvasSize& s = gl_.size();
  const glm::vec4 w = glm::inverse(view_projection()) *
                      glm::vec4(2.0f * x / s.css_width - 1.0f, 1.0f - 2.0f * y / s.css_height, 2.0f * depth - 1.0f, 1.0f);
  return glm::vec3(w) / w.w;
}

glm::vec3 App::project(const glm::vec3& world) const {
  const CanvasSize& s = gl_.size();
  const glm::vec4 clip = view_projection() * glm::vec4(world, 1.0f);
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
      {"silhouette", options_.silhouette},
      {"mode", enum_name(kSurfaceModeNames, options_.mode)},
      {"peels", options_.peels},
      {"opacity", options_.opacity},
      {"peelingSupported", peel_.supported()},
      {"layers", static_cast<int>(surface_layers().size())},
      {"picked", picked_ ? nlohmann::json{{"layer", picked_->hit.layer},
                                          {"face", picked_->hit.face},
                                          {"point", {picked_->point.x, picked_->point.y, picked_->point.z}}}
                         : nlohmann::json(nullptr)},
      {"panelsVisible", options_.show_panels},
      {"inputPending", ui_.input_queued()},
      {"windows", ui_windows()},
      {"viewArea",
       {{"x", view_area_.x}, {"y", view_area_.y}, {"w", view_area_.w}, {"h", view_area_.h},
        {"centre", {picture_.centre.x, picture_.centre.y}}, {"scale", picture_.scale}}},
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
       {{"lost", graphics_lost_},
        {"restores", restores_},
        {"version", gl_.version()},
        {"renderer", gl_.renderer()},
        {"floatRenderTargets", gl_.float_render_targets()},
        {"floatBlending", gl_.float_blending()}}},
      {"lic", lic_.facts(scene_n())},
      {"memory", memory_facts(scene().scene().memory_budget().bytes)},
      {"scene", scene_state_json(scene())},
      {"error", last_error_},
  };
}

void App::apply(const ViewPanelEdits& e) {
  try {
    if (e.mesh) set_mesh(*e.mesh, default_face_count(*e.mesh));
    if (e.faces) set_mesh(mesh_name_, *e.faces);
  } catch (const std::exception& ex) {
    report_error(error_text(ex));
  }
  if (e.reset_camera || e.up_changed) reset_camera();
}

void App::graphics_lost() { graphics_lost_ = true; }

void App::graphics_restored() {
  gl_.restored();
  ui_.graphics_restored();
  opaque_ = OpaquePass();
  peel_ = PeelPass(gl_.float_render_targets(), gl_.float_blending());
  blend_ = BlendPass();
  pick_ = PickPass();
  overlay_ = OverlayPass();
  lic_.graphics_lost();
  gpu_mesh_ = std::make_unique<GpuMesh>(mesh_);
  if (scene_) scene_->graphics_lost();
  graphics_lost_ = false;
  ++restores_;
  request_frames(3);
}

void App::tick(double time_ms) {
  if (graphics_lost_) return;  // frames asked for meanwhile are drawn once restored
  const CanvasSize before = gl_.size();
  if (!(gl_.sync_size() == before)) request_frames(2);
  if (pending_frames_ <= 0) return;
  --pending_frames_;
  draw_frame(time_ms / 1000.0);
}

void App::draw_frame(double time_s) {
  const CanvasSize& s = gl_.size();
  if (scene_ && scene_->jobs().busy()) {  // a heavy edit: a few milliseconds of it per frame
    scene_->jobs().advance();
    request_frames(scene_->jobs().busy() ? 1 : 2);
  }
  if (scene_ && scene_->drag().active() && scene_->update_drag()) request_frames(2);  // the singularity follows the pointer
  if (scene_ && scene_->part_drag().active() && scene_->update_part_drag()) request_frames(2);  // so does a station or layer
  if (hover_at_ && scene_visible()) update_hover();  // before the UI, which shows its tooltip
  // UI first: its edits (a checkbox, a new mesh) show in this very frame.
  const bool more_input = ui_.new_frame(s.css_width, s.css_height, s.pixel_ratio, time_s);
  clear_ui_items();
  update_panel_layout(s.css_width);
  if (options_.show_panels) {
    const MeshFacts shell = facts();
    apply(draw_view_panel(options_, scene_visible() ? nullptr : &shell, mesh_faces_, peel_.supported()));
    draw_lic_controls(lic_.settings(), scene_n());
    if (scene_visible()) draw_scene_panels(*this);
  }
  if (scene_visible()) draw_hover_tooltip(*scene_);
  update_view_area();

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, s.width, s.height);
  glClearColor(options_.background.x, options_.background.y, options_.background.z, 1.0f);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (scene_visible()) scene_->sync_gpu();
  if (scene_visible() && lic_.on()) scene_->show_lic_fields(lic_);

  const FrameView view = frame_view();
  const std::vector<SurfaceLayer> layers = surface_layers();
  SurfaceStyle style;
  style.wireframe = options_.wireframe;
  style.wire_width = options_.wire_width;
  style.silhouette = options_.silhouette;
  if (lic_.on() && lic_.draw(scene_visible() ? nullptr : &mesh_, gpu_mesh_.get(), layers, view, style, time_s)) {
    if (lic_.animating()) request_frames(1);
  } else switch (options_.mode) {
    case SurfaceMode::opaque: opaque_.draw(layers, view, style); break;
    case SurfaceMode::peeling:
      if (peel_.supported()) peel_.draw(layers, view, style, options_.background, std::clamp(options_.peels, 1, 16));
      else blend_.draw(sorted_back_to_front(layers, view), view, style);
      break;
    case SurfaceMode::blending: blend_.draw(layers, view, style); break;
  }

  if (scene_visible()) draw_scene_overlay(*scene_, overlay_, view);
  ui_.render();
  if (more_input) request_frames(1);
  ++frames_;
  notify_frame_drawn(frames_, static_cast<int>(layers.size()));
}

BoundingSphere App::scene_bounds() const {
  if (scene_visible()) return scene_->bounds();
  const BoundingSphere b = gpu_mesh_ ? gpu_mesh_->bounds() : BoundingSphere{};
  if (layer_specs_.empty()) return b;
  // A sphere around every layer's copy of the surface's sphere.
  glm::vec3 centre(0.0f);
  for (const auto& l : layer_specs_) centre += l.translate + l.scale * b.centre;
  centre /= static_cast<float>(layer_specs_.size());
  float radius = 0;
  for (const auto& l : layer_specs_)
    radius = std::max(radius, glm::length(l.translate + l.scale * b.centre - centre) + l.scale * b.radius);
  return {centre, radius};
}

}  // namespace bcs::web
