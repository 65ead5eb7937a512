#pragma once
// The scene's ImGui windows: "Topology" (always shown with the scene: the core report's
// numbers, the Riemann-Hurwitz equation filled in, every check), and "Scene" (surface,
// field design, layers, construction steps). They edit the scene through SceneJobs::run, so
// a failed edit shows the core's message and keeps the scene. Heavy edits (N, surface,
// smoothest field) run as a SceneJob a few milliseconds per frame, with a progress bar and a
// cancel button; the panel is disabled meanwhile, the view stays live.
namespace bcs::web {

class App;
class SceneView;

void draw_scene_panels(App& app);
void draw_topology_panel(const SceneView& view);
void draw_scene_panel(App& app);
// The Scene window's "Cover tools" section (ui/cover_tools_panel.cpp): the tools that act on
// the cover by press and drag, the handle selection and the handle sliders.
void cover_tools_section(SceneView& view);
// The hover tooltip (a singularity's index, an edge's gap, what a cut-graph click would do);
// drawn with or without the panels.
void draw_hover_tooltip(const SceneView& view);

}  // namespace bcs::web
