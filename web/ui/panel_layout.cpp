#include "web/ui/panel_layout.h"

namespace bcs::web {

namespace {
PanelLayout g_layout;
bool g_first = true;
}  // namespace

void update_panel_layout(float css_width) {
  const bool compact = css_width < kCompactPanelWidth;
  g_layout.cond = (g_first || compact != g_layout.compact) ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  g_layout.compact = compact;
  g_first = false;
}

const PanelLayout& panel_layout() { return g_layout; }

}  // namespace bcs::web
