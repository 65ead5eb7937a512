#include "core/field/face_frames.h"

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

FaceFrames face_frames(const SurfaceMesh& mesh) {
  FaceFrames fr;
  const int nf = mesh.num_faces();
  fr.e1.resize(nf);
  fr.e2.resize(nf);
  fr.normal.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const Vec3 n = face_normal(mesh, f);
    const Vec3 a = halfedge_vector(mesh, SurfaceMesh::halfedge(f, 0));
    if (n.squaredNorm() == 0 || a.squaredNorm() == 0)
      throw MeshError("face " + std::to_string(f) +
                      " has zero area, so no tangent plane for a field: add --remove-degenerate");
    fr.normal[f] = n;
    fr.e1[f] = (a - a.dot(n) * n).normalized();
    fr.e2[f] = n.cross(fr.e1[f]);
  }
  return fr;
}

double tangent_angle(const FaceFrames& fr, int f, const Vec3& v) {
  return std::atan2(v.dot(fr.e2[f]), v.dot(fr.e1[f]));
}

Vec3 tangent_vector(const FaceFrames& fr, int f, double angle) {
  return std::cos(angle) * fr.e1[f] + std::sin(angle) * fr.e2[f];
}

}  // namespace bcs
