#include "web/platform/imgui_layer.h"

#include <cfloat>
#include <cmath>
#include <cstdlib>

#include "imgui.h"
#include "imgui_impl_opengl3.h"
#include "imgui_internal.h"

namespace bcs::web {

namespace {
int imgui_key(const std::string& k) {
  static const struct { const char* dom; int key; } table[] = {
      {"Tab", ImGuiKey_Tab},         {"ArrowLeft", ImGuiKey_LeftArrow}, {"ArrowRight", ImGuiKey_RightArrow},
      {"ArrowUp", ImGuiKey_UpArrow}, {"ArrowDown", ImGuiKey_DownArrow}, {"PageUp", ImGuiKey_PageUp},
      {"PageDown", ImGuiKey_PageDown}, {"Home", ImGuiKey_Home},        {"End", ImGuiKey_End},
      {"Insert", ImGuiKey_Insert},   {"Delete", ImGuiKey_Delete},       {"Backspace", ImGuiKey_Backspace},
      {" ", ImGuiKey_Space},         {"Enter", ImGuiKey_Enter},         {"Escape", ImGuiKey_Escape},
      {"a", ImGuiKey_A}, {"c", ImGuiKey_C}, {"v", ImGuiKey_V}, {"x", ImGuiKey_X}, {"y", ImGuiKey_Y}, {"z", ImGuiKey_Z},
      {"A", ImGuiKey_A}, {"C", ImGuiKey_C}, {"V", ImGuiKey_V}, {"X", ImGuiKey_X}, {"Y", ImGuiKey_Y}, {"Z", ImGuiKey_Z},
  };
  for (const auto& e : table)
    if (k == e.dom) return e.key;
  return -1;
}
}  // namespace

ImGuiLayer::ImGuiLayer(float pixel_ratio) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no file system; window placement is the app's
  io.BackendPlatformName = "bcs_web";
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 6.0f;
  style.FrameRounding = 4.0f;
  style.GrabRounding = 4.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 0.92f;
  ImGui_ImplOpenGL3_Init("#version 300 es");
  rebuild_font(pixel_ratio);
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::graphics_restored() {
  ImGui_ImplOpenGL3_Shutdown();  // deletes the lost objects (no-ops on a restored context)
  ImGui_ImplOpenGL3_Init("#version 300 es");
  rebuild_font(font_ratio_);
}

void ImGuiLayer::rebuild_font(float pixel_ratio) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig cfg;
  cfg.SizePixels = std::round(13.0f * pixel_ratio);
  io.Fonts->AddFontDefault(&cfg);
  io.FontGlobalScale = 1.0f / pixel_ratio;
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  font_ratio_ = pixel_ratio;
}

void ImGuiLayer::mouse_move(float x, float y) { queue_.push_back({Event::move, x, y}); }
void ImGuiLayer::mouse_button(int b, bool down) {
  if (b >= 0 && b < 5) queue_.push_back({Event::button, 0, 0, b, down});
}
void ImGuiLayer::mouse_wheel(float dx, float dy) { queue_.push_back({Event::wheel, dx, dy}); }
void ImGuiLayer::mouse_leave() { queue_.push_back({Event::leave}); }
void ImGuiLayer::key(const std::string& dom_key, bool down) {
  const int k = imgui_key(dom_key);
  if (k >= 0) queue_.push_back({Event::key, 0, 0, k, down});
}
void ImGuiLayer::modifiers(bool ctrl, bool shift, bool alt, bool super) {
  queue_.push_back({Event::mods, 0, 0, (ctrl ? 1 : 0) | (shift ? 2 : 0) | (alt ? 4 : 0) | (super ? 8 : 0)});
}
void ImGuiLayer::text(unsigned c) { queue_.push_back({Event::text, 0, 0, static_cast<int>(c)}); }
void ImGuiLayer::hover_frame() { queue_.push_back({Event::frame}); }

std::string ImGuiLayer::text_entry() const {
  const ImGuiContext& g = *GImGui;
  if (g.ActiveId == 0 || g.InputTextState.ID != g.ActiveId) return "";
  const char* initial = g.InputTextState.InitialTextA.Data;
  if (!initial || !*initial) return "text";
  char* end = nullptr;
  std::strtod(initial, &end);
  while (end && *end == ' ') ++end;
  return end && *end == 0 && end != initial ? "decimal" : "text";
}

bool ImGuiLayer::new_frame(float width, float height, float pixel_ratio, double time) {
  if (pixel_ratio != font_ratio_) rebuild_font(pixel_ratio);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(width, height);
  io.DisplayFramebufferScale = ImVec2(pixel_ratio, pixel_ratio);
  io.DeltaTime = last_time_ < 0 ? 1.0f / 60.0f : static_cast<float>(std::max(time - last_time_, 1e-4));
  last_time_ = time;
  // Replay queued input up to and including the first button or key transition.
  while (!queue_.empty()) {
    const Event e = queue_.front();
    queue_.pop_front();
    bool transition = false;
    switch (e.kind) {
      case Event::move: io.MousePos = ImVec2(e.x, e.y); break;
      case Event::leave: io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX); break;
      case Event::wheel: io.MouseWheelH += e.x; io.MouseWheel += e.y; break;
      case Event::mods:
        io.KeyCtrl = e.code & 1; io.KeyShift = e.code & 2; io.KeyAlt = e.code & 4; io.KeySuper = e.code & 8;
        break;
      case Event::text: io.AddInputCharacter(static_cast<unsigned>(e.code)); break;
      case Event::button:
        transition = io.MouseDown[e.code] != e.down;
        io.MouseDown[e.code] = e.down;
        break;
      case Event::key:
        transition = io.KeysDown[e.code] != e.down;
        io.KeysDown[e.code] = e.down;
        break;
      case Event::frame: transition = true; break;
    }
    if (transition) break;
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  return !queue_.empty();
}

void ImGuiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::window_at(float x, float y) const {
  const ImGuiContext& g = *GImGui;
  for (const ImGuiWindow* w : g.Windows)
    if (w->Active && !w->Hidden && !(w->Flags & ImGuiWindowFlags_NoMouseInputs) &&
        w->OuterRectClipped.Contains(ImVec2(x, y)))
      return true;
  return false;
}

bool ImGuiLayer::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace bcs::web
