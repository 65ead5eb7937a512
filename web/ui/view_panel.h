#pragma once
// The ImGui "View" window: mesh choice, wireframe, colours, up axis, camera reset, and the
// current mesh's counts. It edits ViewOptions in place and returns the edits that need the
// app (a new mesh, a camera reset); it never touches the scene or GL itself.
#include <optional>
#include <string>

#include "web/ui/view_options.h"

namespace bcs::web {

struct MeshFacts {
  std::string name;
  int vertices = 0, edges = 0, faces = 0, euler_characteristic = 0;
};

struct ViewPanelEdits {
  std::optional<std::string> mesh;   // switch to this built-in mesh
  std::optional<int> faces;          // rebuild the current one at this resolution
  bool reset_camera = false;
  bool up_changed = false;
};

// `peeling_supported`: whether this browser can run dual depth peeling (else the panel says
// that translucency falls back to sorted blending). `mesh` is the shell's surface: null while
// the scene is shown (its surface is chosen, and counted, in the Scene and Topology windows).
ViewPanelEdits draw_view_panel(ViewOptions& options, const MeshFacts* mesh, int requested_faces,
                               bool peeling_supported);

}  // namespace bcs::web
