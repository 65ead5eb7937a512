#pragma once
// The deformation-handle triangles being selected (no GL): cover faces of
// realization().cover, toggled by clicks and added by lassos with the "select handles" tool,
// highlighted on the cover. "Make handle" turns them into a deformation handle
// (Scene::set_deformation_handles), which the Scene panel's sliders then move
// (Scene::set_handle_motion). The selection is the view's, not the scene's (no undo step);
// it is dropped when the realized cover changes, since its face ids are that cover's.
#include <vector>

#include "core/cover/verified_cover.h"

namespace bcs::web {

class HandleSelection {
 public:
  const std::vector<int>& faces() const { return faces_; }  // sorted, no repeats
  bool contains(int face) const;
  void toggle(int face);
  void add(const std::vector<int>& faces);
  void clear() { faces_.clear(); }
  // Keeps the selection while `cover` is the one it was made on; drops it otherwise.
  void follow(const VerifiedCover* cover);
  // The handle the Scene panel's sliders and the on-screen gizmo move (clamped by callers).
  int active_handle = 0;

 private:
  std::vector<int> faces_;
  const VerifiedCover* cover_ = nullptr;
};

}  // namespace bcs::web
