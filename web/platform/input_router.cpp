#include "web/platform/input_router.h"

#include <algorithm>
#include <cmath>

#include <emscripten.h>

namespace bcs::web {

namespace {
constexpr float kOrbitPerPixel = 0.008f;   // radians
constexpr float kKeyOrbit = 5.0f * 3.14159265f / 180.0f;
constexpr float kKeyZoom = 1.15f;
constexpr float kClickSlop = 4.0f;         // CSS pixels a click may move
constexpr double kDoubleClickMs = 400;     // as the common desktop default
constexpr float kDoubleClickSlop = 8.0f;   // CSS pixels between the two clicks
}  // namespace

void InputRouter::camera_drag(Drag drag, glm::vec2 d) {
  if (drag == Drag::orbit) orbit(camera_, -d.x * kOrbitPerPixel, d.y * kOrbitPerPixel);
  if (drag == Drag::pan) pan(camera_, d.x, d.y, viewport_height);
}

void InputRouter::clicked(float x, float y) {
  const double now = emscripten_get_now();
  const glm::vec2 p(x, y);
  const bool second = now - last_click_ms_ < kDoubleClickMs && glm::length(p - last_click_pos_) <= kDoubleClickSlop;
  last_click_ms_ = second ? -1e9 : now;  // a third click starts a new pair
  last_click_pos_ = p;
  if (on_click) on_click(x, y);
  if (second && on_double_click) on_double_click(x, y);
}

void InputRouter::start_pinch() {
  pinch_distance_ = std::max(glm::length(touches_[0].pos - touches_[1].pos), 1.0f);
  pinch_mid_ = 0.5f * (touches_[0].pos + touches_[1].pos);
}

void InputRouter::pointer_down(int id, PointerKind kind, float x, float y, int button, bool shift) {
  const glm::vec2 p(x, y);
  press_pos_ = p;
  press_moved_ = false;
  if (kind != PointerKind::touch) {
    ui_.mouse_move(x, y);
    ui_.mouse_button(button, true);  // a click over the void also unfocuses ImGui windows
    if (mouse_drag_ == Drag::none && !ui_.window_at(x, y)) {
      mouse_drag_ = (button == 0 && !shift) ? Drag::orbit : Drag::pan;
      last_mouse_ = p;
    }
    return;
  }
  if (touches_.empty() && ui_touch_ < 0 && ui_.window_at(x, y)) {
    ui_touch_ = id;
    ui_.mouse_move(x, y);
    ui_.hover_frame();  // ImGui sees the finger over the widget before it presses (imgui_layer.h)
    ui_.mouse_button(0, true);
    return;
  }
  if (id == ui_touch_ || touches_.size() >= 2) return;
  touches_.push_back({id, p});
  if (touches_.size() == 2) start_pinch();
}

void InputRouter::pointer_move(int id, PointerKind kind, float x, float y) {
  const glm::vec2 p(x, y);
  if (glm::length(p - press_pos_) > kClickSlop) press_moved_ = true;
  if (kind != PointerKind::touch) {
    ui_.mouse_move(x, y);
    if (mouse_drag_ != Drag::none) camera_drag(mouse_drag_, p - last_mouse_);
    last_mouse_ = p;
    return;
  }
  if (id == ui_touch_) {
    ui_.mouse_move(x, y);
    return;
  }
  auto it = std::find_if(touches_.begin(), touches_.end(), [&](const Touch& t) { return t.id == id; });
  if (it == touches_.end()) return;
  const glm::vec2 before = it->pos;
  it->pos = p;
  if (touches_.size() == 1) {
    camera_drag(Drag::orbit, p - before);
    return;
  }
  const float dist = std::max(glm::length(touches_[0].pos - touches_[1].pos), 1.0f);
  const glm::vec2 mid = 0.5f * (touches_[0].pos + touches_[1].pos);
  zoom(camera_, dist / pinch_distance_);
  camera_drag(Drag::pan, mid - pinch_mid_);
  pinch_distance_ = dist;
  pinch_mid_ = mid;
}

void InputRouter::pointer_up(int id, PointerKind kind, float x, float y, int button) {
  const bool click = !press_moved_;
  if (kind != PointerKind::touch) {
    ui_.mouse_move(x, y);
    ui_.mouse_button(button, false);
    const bool was_camera = mouse_drag_ != Drag::none;
    mouse_drag_ = Drag::none;
    if (was_camera && click && button == 0) clicked(x, y);
    return;
  }
  if (id == ui_touch_) {
    ui_.mouse_button(0, false);
    ui_.mouse_leave();  // a finger does not hover
    ui_touch_ = -1;
    return;
  }
  const size_t before = touches_.size();
  touches_.erase(std::remove_if(touches_.begin(), touches_.end(), [&](const Touch& t) { return t.id == id; }),
                 touches_.end());
  if (before == 1 && touches_.empty() && click) clicked(x, y);
  if (before == 2) press_moved_ = true;  // lifting one of two fingers is not a tap
}

void InputRouter::pointer_cancel(int id) {
  if (id == ui_touch_) {
    ui_.mouse_button(0, false);
    ui_.mouse_leave();
    ui_touch_ = -1;
  }
  touches_.erase(std::remove_if(touches_.begin(), touches_.end(), [&](const Touch& t) { return t.id == id; }),
                 touches_.end());
  mouse_drag_ = Drag::none;
}

void InputRouter::mouse_leave() {
  if (mouse_drag_ == Drag::none) ui_.mouse_leave();
}

void InputRouter::wheel(float x, float y, float dy) {
  if (ui_.window_at(x, y)) {
    ui_.mouse_move(x, y);
    ui_.mouse_wheel(0, -dy / 100.0f);
  } else {
    zoom(camera_, std::exp(-dy * 0.0015f));
  }
}

bool InputRouter::key(const std::string& key, bool down, bool ctrl, bool shift, bool alt, bool super,
                      unsigned codepoint) {
  ui_.modifiers(ctrl, shift, alt, super);
  ui_.key(key, down);
  if (ui_.wants_keyboard()) {
    if (down && codepoint && !ctrl && !super) ui_.text(codepoint);
    return true;
  }
  if (!down || ctrl || alt || super) return false;
  if (key == "ArrowLeft") orbit(camera_, kKeyOrbit, 0);
  else if (key == "ArrowRight") orbit(camera_, -kKeyOrbit, 0);
  else if (key == "ArrowUp") orbit(camera_, 0, kKeyOrbit);
  else if (key == "ArrowDown") orbit(camera_, 0, -kKeyOrbit);
  else if (key == "+" || key == "=") zoom(camera_, kKeyZoom);
  else if (key == "-" || key == "_") zoom(camera_, 1.0f / kKeyZoom);
  else if ((key == "r" || key == "R") && on_reset) on_reset();
  else return false;
  return true;
}

}  // namespace bcs::web
