#pragma once
// The GPU buffers of the scene's drawn surfaces: the cover base (drawn surface 0) and one
// GpuMesh per cover layer (drawn surface 1 + l, faces l * F .. (l + 1) * F - 1 of the cover,
// so each gets its own colour and model matrix), and the fields LIC shows on them. Rebuilt
// only when the cover stage changes; layout edits move them by matrices (scene_layout.h).
//
// A realization (core/realize) plugs in at sync(): its per-vertex positions of the cover
// replace the cover mesh's own (colocated) ones in the layers' buffers, and the layers' model
// matrices keep only the arrangement's offset. A tube realization's docking stations are drawn
// apart (drawn surface N + 1, in a neutral colour: a station joins every layer), so each
// layer's buffer holds its layer's faces and its tubes'.
#include <memory>
#include <vector>

#include "core/cover/verified_cover.h"
#include "core/field/face_frames.h"
#include "core/scene/realization_stage.h"
#include "web/render/gpu_mesh.h"
#include "web/scene/lic_view.h"

namespace bcs::web {

class DrawnSurfaces {
 public:
  // Uploads `cover` unless the buffers already show that stage (needs the GL context).
  // Returns whether it uploaded; upload_ms() is then the time it took, glFinish included.
  // With `realized` (a realization that places the vertices itself), its cover (for tubes the
  // one on the refined base, drawn with that base) at its positions.
  bool sync(const VerifiedCover& cover, const RealizationStage* realized = nullptr);
  bool empty() const { return !base_; }
  const GpuMesh* base() const { return base_.get(); }
  int num_layers() const { return static_cast<int>(layers_.size()); }
  const GpuMesh* layer(int l) const { return layers_[l].get(); }
  const GpuMesh* stations() const { return stations_.get(); }  // drawn surface N + 1, or null
  // The cover face drawn surface `surface` (>= 1) shows as its face `face`; -1 for none.
  int cover_face(int surface, int face) const;
  // The cover base's face frames (the directions fibers and glyphs carry).
  const FaceFrames& frames() const { return frames_; }
  double upload_ms() const { return upload_ms_; }

  // Hands LIC the fields of what is drawn, once per upload: the base with its N-RoSy, each
  // layer with the lifted field its faces carry (N = 1): on a realization pushed forward onto
  // the realized faces (core/realize/realized_field.h), so the streaks follow the drawn
  // surface. A realized face with no tangent plane turns LIC off with the reason (LicView::fail).
  void show_lic_fields(LicView& lic);

 private:
  const VerifiedCover* shown_ = nullptr;  // the cover stage the buffers show
  const std::vector<Vec3>* shown_positions_ = nullptr;  // the realization's positions, or none
  std::unique_ptr<GpuMesh> base_;
  std::vector<std::unique_ptr<GpuMesh>> layers_;
  std::unique_ptr<GpuMesh> stations_;
  std::vector<std::vector<int>> faces_;  // per drawn surface 1 + i: its cover faces, in drawing order
  FaceFrames frames_;
  int generation_ = 0, lic_generation_ = -1;  // uploads / uploads whose fields LIC has
  double upload_ms_ = 0;
};

}  // namespace bcs::web
