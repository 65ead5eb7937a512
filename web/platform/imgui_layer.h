#pragma once
// Dear ImGui inside the canvas, without GLFW: this is ImGui's platform side (display size,
// pixel ratio, time, input) fed from browser events, plus its OpenGL ES 3 renderer.
// ImGui works in CSS pixels; the font is rasterised at the device pixel ratio so text stays
// sharp on high-DPI screens.
// Input is queued and replayed at most one button or key transition per frame: ImGui 1.86
// polls state once per frame, so a click that starts and ends between two slow frames
// (SwiftShader, a busy laptop) would otherwise be lost.
// A finger does not hover: hover_frame() gives ImGui one frame with the pointer in place
// before a touch presses, as a mouse would have. Without it the collapse arrow is not yet
// hovered when pressed, so ImGui also reads a quick second tap there as a double-click on
// the title bar, which folds the window a second time (taps seemed to be ignored).
#include <deque>
#include <string>

namespace bcs::web {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(float pixel_ratio);  // needs a current WebGL2 context
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void mouse_move(float x, float y);  // CSS pixels from the canvas's top-left corner
  void mouse_button(int button, bool down);  // 0 left, 1 right, 2 middle
  void mouse_wheel(float dx, float dy);      // ImGui units (1 = a few lines)
  void mouse_leave();
  void key(const std::string& dom_key, bool down);  // KeyboardEvent.key; unknown keys ignored
  void modifiers(bool ctrl, bool shift, bool alt, bool super);
  void text(unsigned codepoint);
  void hover_frame();  // what was queued so far is replayed in a frame of its own

  // What an ImGui text field being edited wants typed into it, for the page's soft keyboard:
  // "" (none is being edited), "decimal" (its text was a number when it was activated: the
  // app's fields are all numbers, typed N or a slider's value) or "text".
  std::string text_entry() const;
  bool input_queued() const { return !queue_.empty(); }

  // Begins an ImGui frame for a `width` x `height` CSS-pixel canvas. Returns true when input
  // is still queued (the caller should draw another frame soon).
  bool new_frame(float width, float height, float pixel_ratio, double time_seconds);
  void render();  // ends the frame and draws it into the bound framebuffer
  // The WebGL context was lost and restored: the renderer's shaders, buffers and font
  // texture are made again (the windows, their places and input are ImGui's, kept).
  void graphics_restored();

  // Is a visible ImGui window (or popup) under this point, as of the last frame?
  bool window_at(float x, float y) const;
  bool wants_keyboard() const;  // an ImGui widget is active (typing goes to it)

 private:
  struct Event {
    enum Kind { move, button, wheel, key, mods, text, leave, frame } kind;
    float x = 0, y = 0;
    int code = 0;
    bool down = false;
  };
  void rebuild_font(float pixel_ratio);
  std::deque<Event> queue_;
  float font_ratio_ = 0;
  double last_time_ = -1;
};

}  // namespace bcs::web
