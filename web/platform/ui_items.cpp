#include "web/platform/ui_items.h"

#include <map>

#include "imgui.h"

namespace bcs::web {

namespace {
std::map<std::string, ImVec4>& items() {
  static std::map<std::string, ImVec4> m;
  return m;
}
}  // namespace

void clear_ui_items() { items().clear(); }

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

}  // namespace bcs::web
