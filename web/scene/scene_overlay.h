#pragma once
// The scene's overlay glyphs over the drawn surfaces (web/render/overlay_pass.h): on the base
// the cut graph, the essential cut graph, the generator loops, the singularities (vermillion
// positive, blue negative, bigger for higher order), a dragged singularity's target and a
// two-click tool's first vertex; on the layers the ramification points; the construction
// step shown; per-face field directions; the fiber (pinned, else hovered) with the direction
// each cover point carries. One batch per drawn surface, with its model matrix.
#include "web/render/overlay_pass.h"

namespace bcs::web {

class SceneView;

// What the overlay shows (the Scene panel's checkboxes, the bridge's setSceneOverlay).
struct OverlayOptions {
  bool cut_graph = false, essential = true, generators = true, glyphs = true;
  // Per-face direction glyphs: the N directions from base face centroids, the one direction
  // each cover face carries on the layers; on every stride-th face when there are many.
  bool directions = false;
};
inline constexpr int kMaxDirectionFaces = 600;  // faces with direction glyphs: more would be a blur
// Every how many faces of `faces` a direction glyph is drawn.
int direction_face_stride(int faces);

void draw_scene_overlay(const SceneView& view, OverlayPass& pass, const FrameView& frame);

}  // namespace bcs::web
