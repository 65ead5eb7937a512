#include "web/scene/drawn_surfaces.h"

#include <GLES3/gl3.h>

#include <chrono>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/field/rosy_field.h"
#include "core/mesh/geometry.h"
#include "core/realize/realized_field.h"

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
  lic.clear_fields();
  const VerifiedCover& vc = *shown_;
  const BranchedCover& c = vc.cover;
  lic.show_field(base_.get(), vc.safe.mesh, rosy_vectors(frames_, vc.safe.field), c.N);
  // The lifted field per cover face: on a realization pushed forward onto the realized faces
  // (it turns with a turned layer and shears with a smoothed or swept face), else the base's
  // direction the face carries.
  std::vector<Vec3> vectors;
  SurfaceMesh realized;
  if (shown_positions_) {
    try {
      realized = c.mesh;
      realized.positions() = *shown_positions_;
      vectors = rosy_vectors(face_frames(realized), realized_lifted_field(c, vc.safe.mesh, vc.safe.field, realized));
    } catch (const Error& e) {  // a degenerate realized face has no tangent plane
      lic.fail(std::string("LIC cannot push the lifted field onto this realization: ") + e.what());
      return;
    }
  } else {
    vectors.resize(c.mesh.num_faces());
    for (int cf = 0; cf < c.mesh.num_faces(); ++cf)
      vectors[cf] = rosy_direction(frames_, vc.safe.field, c.base_face(cf), c.direction(cf));
  }
  const std::vector<Vec3>& positions = shown_positions_ ? *shown_positions_ : c.mesh.positions();
  // Each drawn surface alone (its faces, the cover's vertex ids), with its faces' vectors: the
  // layers, and on tubes the docking stations drawn as a surface of their own.
  const auto show = [&](const GpuMesh* gpu, const std::vector<int>& faces) {
    std::vector<std::array<int, 3>> tris;
    std::vector<Vec3> v;
    for (int f : faces) tris.push_back(c.mesh.triangle(f)), v.push_back(vectors[f]);
    const int n = static_cast<int>(tris.size());
    lic.show_field(gpu, SurfaceMesh::from_gluing(positions, std::move(tris), std::vector<int>(3 * n, -1)), v, 1);
  };
  for (int l = 0; l < num_layers(); ++l) show(layers_[l].get(), faces_[l]);
  if (stations_) show(stations_.get(), faces_.back());
  lic_generation_ = generation_;  // after a failure, turning LIC on again tries again
}

}  // namespace bcs::web
