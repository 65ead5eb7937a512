#pragma once
// The scene's ImGui windows: "Topology" (always shown with the scene: the core report's
// numbers, the Riemann-Hurwitz equation filled in, every check), and "Scene" (surface,
// field design, layers, construction steps). They edit the scene through SceneView::run, so
// a failed edit shows the core's message and keeps the scene. Heavy edits (N, surface,
// smoothest field) run as a SceneJob a few milliseconds per frame, with a progress bar and a
// cancel button; the panel is disabled meanwhile, the view stays live.
#include <string>

#include "core/cover/verify_cover.h"

namespace bcs::web {

class App;
class SceneView;

void draw_scene_panels(App& app);
void draw_topology_panel(const SceneView& view);
void draw_scene_panel(App& app);
// The hover tooltip (a singularity's index, an edge's gap, what a cut-graph click would do);
// drawn with or without the panels.
void draw_hover_tooltip(const SceneView& view);

// "chi(B) = N chi(S) - sum (N - gcd(k, N)) : -2 = 2*0 - 2*(2-1)" from the report's numbers.
std::string riemann_hurwitz_line(const CoverReport& report);

}  // namespace bcs::web
