#include "web/scene/drawn_surfaces.h"

#include <GLES3/gl3.h>

#include <chrono>

#include "core/common/stopwatch.h"
#include "core/field/rosy_field.h"
#include "core/mesh/geometry.h"

namespace bcs::web {

bool DrawnSurfaces::sync(const VerifiedCover& scene_cover, const RealizationStage* realized) {
  const VerifiedCover& vc = realized ? *realized->cover : scene_cover;
  const std::vector<Vec3>* positions_at = realized ? &realized->positions() : nullptr;
  if (shown_ == &vc && shown_positions_ == positions_at && base_) return false;
  shown_ = &vc;
  shown_positions_ = positions_at;
  const auto t0 = std::chrono::steady_clock::now();
  const BranchedCover& c = vc.cover;
  base_ = std::make_unique<GpuMesh>(vc.safe.mesh);
  const std::vector<Vec3>& positions = positions_at ? *positions_at : c.mesh.positions();
  const std::vector<Vec3> normals = realized ? vertex_normals(realized->mesh()) : vertex_normals(c.mesh);
  layers_.clear();
  faces_.assign(c.N, {});
  std::vector<int> station_faces;
  const std::vector<RealizedPart>* part = realized && realized->tubes ? &realized->tubes->face_part : nullptr;
  for (int l = 0; l < c.N; ++l) {
    for (int f = l * c.base_faces; f < (l + 1) * c.base_faces; ++f)
      (part && (*part)[f] == RealizedPart::station ? station_faces : faces_[l]).push_back(f);
    layers_.push_back(std::make_unique<GpuMesh>(c.mesh, positions, normals, faces_[l]));
  }
  stations_.reset();
  if (!station_faces.empty()) {
    stations_ = std::make_unique<GpuMesh>(c.mesh, positions, normals, station_faces);
    faces_.push_back(std::move(station_faces));
  }
  frames_ = face_frames(vc.safe.mesh);
  ++generation_;
  glFinish();  // the upload is part of the measured edit
  upload_ms_ = ms_since(t0);
  return true;
}

int DrawnSurfaces::cover_face(int surface, int face) const {
  const int i = surface - 1;
  if (i < 0 || i >= static_cast<int>(faces_.size()) || face < 0 || face >= static_cast<int>(faces_[i].size())) return -1;
  return faces_[i][face];
}

void DrawnSurfaces::show_lic_fields(LicView& lic) {
  if (!base_ || !shown_ || lic_generation_ == generation_) return;
  lic_generation_ = generation_;
  lic.clear_fields();
  const VerifiedCover& vc = *shown_;
  const BranchedCover& c = vc.cover;
  lic.show_field(base_.get(), vc.safe.mesh, rosy_vectors(frames_, vc.safe.field), c.N);
  // The lifted field on realized positions needs pushing forward (realized_field.h): until
  // then LIC draws the base's field only.
  for (int l = 0; !shown_positions_ && l < num_layers(); ++l) {
    // Layer l alone (its faces, the cover's vertex ids), with the lifted vector field.
    std::vector<std::array<int, 3>> tris(c.mesh.triangles().begin() + l * c.base_faces,
                                         c.mesh.triangles().begin() + (l + 1) * c.base_faces);
    std::vector<Vec3> vectors(c.base_faces);
    for (int f = 0; f < c.base_faces; ++f) {
      const int cf = c.cover_face(l, f);
      vectors[f] = rosy_direction(frames_, vc.safe.field, c.base_face(cf), c.direction(cf));
    }
    const SurfaceMesh layer = SurfaceMesh::from_gluing(c.mesh.positions(), std::move(tris),
                                                       std::vector<int>(3 * c.base_faces, -1));
    lic.show_field(layers_[l].get(), layer, vectors, 1);
  }
}

}  // namespace bcs::web
