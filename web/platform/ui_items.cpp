#include "web/platform/ui_items.h"

#include <map>
#include <vector>

#include "imgui.h"
#include "imgui_internal.h"

namespace bcs::web {

namespace {
std::map<std::string, ImVec4>& items() {
  static std::map<std::string, ImVec4> m;
  return m;
}

}  // namespace

struct Control {
  std::string window, label;  // label: the text shown (before any "##")
  ImVec4 rect;
};
std::vector<Control>& controls() {
  static std::vector<Control> c;
  return c;
}

void clear_ui_items() {
  items().clear();
  controls().clear();
  ImGui::GetCurrentContext()->TestEngineHookItems = true;  // every widget then reports its label
}

void note_ui_item(const std::string& name) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  items()[name] = ImVec4(lo.x, lo.y, hi.x - lo.x, hi.y - lo.y);
}

void note_ui_window(const std::string& name) {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  items()["window:" + name] = ImVec4(pos.x, pos.y, size.x, size.y);
}

nlohmann::json ui_items() {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, r] : items()) j[name] = {{"x", r.x}, {"y", r.y}, {"w", r.z}, {"h", r.w}};
  return j;
}

nlohmann::json ui_controls() {
  nlohmann::json j = nlohmann::json::array();
  for (const Control& c : controls())
    j.push_back({{"window", c.window}, {"label", c.label}, {"x", c.rect.x}, {"y", c.rect.y}, {"w", c.rect.z}, {"h", c.rect.w}});
  return j;
}

nlohmann::json ui_windows() {
  nlohmann::json j = nlohmann::json::array();
  for (const ImGuiWindow* w : GImGui->Windows) {
    if (!w->Active || w->Hidden || w->IsFallbackWindow || (w->Flags & ImGuiWindowFlags_ChildWindow)) continue;
    const ImGuiWindowFlags f = w->Flags;
    const char* kind = (f & ImGuiWindowFlags_Tooltip) ? "tooltip"
                       : (f & ImGuiWindowFlags_Popup) ? "popup"
                       : (f & ImGuiWindowFlags_NoMouseInputs) ? "label"
                                                             : "panel";
    j.push_back({{"name", w->Name}, {"x", w->Pos.x}, {"y", w->Pos.y},
                 {"w", w->Size.x}, {"h", w->Size.y}, {"collapsed", w->Collapsed}, {"kind", kind}});
  }
  return j;
}

}  // namespace bcs::web

// Dear ImGui's item hooks (built with IMGUI_ENABLE_TEST_ENGINE, see web/CMakeLists.txt): each
// widget drawn reports its label; ui_controls() lists them, so a test can find a control
// that shows no name. The other hooks are unused.
void ImGuiTestEngineHook_ItemAdd(ImGuiContext*, const ImRect&, ImGuiID) {}
void ImGuiTestEngineHook_Log(ImGuiContext*, const char*, ...) {}
const char* ImGuiTestEngine_FindItemDebugLabel(ImGuiContext*, ImGuiID) { return nullptr; }
void ImGuiTestEngineHook_ItemInfo(ImGuiContext* ctx, ImGuiID, const char* label, ImGuiItemStatusFlags) {
  const ImGuiWindow* w = ctx->CurrentWindow;
  const ImRect& r = ctx->LastItemData.Rect;
  const char* shown_end = ImGui::FindRenderedTextEnd(label ? label : "");
  bcs::web::controls().push_back({w ? w->Name : "", std::string(label ? label : "", shown_end),
                                  ImVec4(r.Min.x, r.Min.y, r.GetWidth(), r.GetHeight())});
}
