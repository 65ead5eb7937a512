#include "core/field/transport.h"

#include "core/mesh/geometry.h"

namespace bcs {

std::vector<double> edge_transport(const SurfaceMesh& mesh, const FaceFrames& frames) {
  std::vector<double> t(mesh.num_edges(), 0.0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e);
    const int h2 = mesh.twin(h);
    if (h2 < 0) continue;
    const Vec3 v = halfedge_vector(mesh, h);  // the same vector seen from both faces
    t[e] = tangent_angle(frames, SurfaceMesh::face_of(h2), v) - tangent_angle(frames, SurfaceMesh::face_of(h), v);
  }
  return t;
}

}  // namespace bcs
