#pragma once
// Turns browser input (forwarded by public/js/input.js through the bridge) into camera moves
// and Dear ImGui input. ImGui only gets what happens over its windows (or what started
// there); everything else drives the camera, and keys reach the app only while the canvas
// has focus, so the page around it (lesson text, links, Tab navigation) keeps its keyboard.
//   mouse: left drag orbit, right/middle or shift+left drag pan, wheel zoom, click = pick
//   touch: one finger orbit, two fingers pinch zoom + pan, tap = pick
//   keys:  arrows orbit, + / - zoom, R reset
// Coordinates are CSS pixels from the canvas's top-left corner.
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/common/enum_names.h"
#include "web/platform/imgui_layer.h"
#include "web/render/camera.h"

namespace bcs::web {

// The pointer events public/js/input.js forwards, by the names in these tables (the bridge
// binds them to JS as Module.PointerPhase and Module.PointerKind: one definition for both
// sides). The kinds are the DOM's pointerType names.
enum class PointerPhase { down, move, up, cancel, leave };
inline constexpr EnumName<PointerPhase> kPointerPhaseNames[] = {{PointerPhase::down, "down"},
                                                                {PointerPhase::move, "move"},
                                                                {PointerPhase::up, "up"},
                                                                {PointerPhase::cancel, "cancel"},
                                                                {PointerPhase::leave, "leave"}};
enum class PointerKind { mouse, touch, pen };
inline constexpr EnumName<PointerKind> kPointerKindNames[] = {
    {PointerKind::mouse, "mouse"}, {PointerKind::touch, "touch"}, {PointerKind::pen, "pen"}};

class InputRouter {
 public:
  InputRouter(ImGuiLayer& ui, OrbitCamera& camera) : ui_(ui), camera_(camera) {}

  std::function<void()> on_reset;                // R key
  std::function<void(float, float)> on_click;    // press + release without moving
  float viewport_height = 1;                     // CSS pixels, for panning

  void pointer_down(int id, PointerKind kind, float x, float y, int button, bool shift);
  void pointer_move(int id, PointerKind kind, float x, float y);
  void pointer_up(int id, PointerKind kind, float x, float y, int button);
  void pointer_cancel(int id);
  void mouse_leave();
  void wheel(float x, float y, float dy_pixels);
  // Returns true when the key was used (the page should not also act on it).
  bool key(const std::string& key, bool down, bool ctrl, bool shift, bool alt, bool super, unsigned codepoint);

 private:
  struct Touch {
    int id;
    glm::vec2 pos;
  };
  enum class Drag { none, orbit, pan };
  void camera_drag(Drag drag, glm::vec2 delta);
  void start_pinch();

  ImGuiLayer& ui_;
  OrbitCamera& camera_;
  Drag mouse_drag_ = Drag::none;
  glm::vec2 last_mouse_{0};
  glm::vec2 press_pos_{0};
  bool press_moved_ = false;
  std::vector<Touch> touches_;  // fingers driving the camera (at most two)
  int ui_touch_ = -1;           // finger driving ImGui as a mouse
  float pinch_distance_ = 1;
  glm::vec2 pinch_mid_{0};
};

}  // namespace bcs::web
