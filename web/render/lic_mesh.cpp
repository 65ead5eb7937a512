#include "web/render/lic_mesh.h"

#include <string>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs::web {

namespace {
// Position, normal, u, w per corner; throws as LicMesh's constructor says.
std::vector<float> field_corners(const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N) {
  if (N < 1 || N > kMaxLicN)
    throw Error("line integral convolution shows fields with N from 1 to " + std::to_string(kMaxLicN) +
                ", got N = " + std::to_string(N));
  if (static_cast<int>(face_vectors.size()) != mesh.num_faces())
    throw Error("the field has " + std::to_string(face_vectors.size()) + " vectors but the mesh has " +
                std::to_string(mesh.num_faces()) + " faces");
  const std::vector<Vec3> normals = vertex_normals(mesh);
  std::vector<float> data;
  data.reserve(static_cast<size_t>(mesh.num_faces()) * 36);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 n = face_normal(mesh, f);
    Vec3 u = face_vectors[f] - face_vectors[f].dot(n) * n;
    if (!u.allFinite() || !(u.norm() > 1e-12 * face_vectors[f].norm()))
      throw Error("the field has no tangent direction on face " + std::to_string(f));
    u.normalize();
    const Vec3 w = n.cross(u);
    for (int v : mesh.triangle(f)) {
      for (const Vec3& a : {mesh.position(v), normals[v], u, w}) append_vec3(data, a);
    }
  }
  return data;
}
}  // namespace

LicMesh::LicMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N)
    : gpu_(field_corners(mesh, face_vectors, N), 4, bounding_sphere(mesh)), n_(N) {}

}  // namespace bcs::web
