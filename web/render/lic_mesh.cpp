#include "web/render/lic_mesh.h"

#include <string>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs::web {

LicMesh::LicMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N)
    : num_faces_(mesh.num_faces()), n_(N), bounds_(bounding_sphere(mesh)) {
  if (N < 1 || N > kMaxLicN)
    throw Error("line integral convolution shows fields with N from 1 to " + std::to_string(kMaxLicN) +
                ", got N = " + std::to_string(N));
  if (static_cast<int>(face_vectors.size()) != num_faces_)
    throw Error("the field has " + std::to_string(face_vectors.size()) + " vectors but the mesh has " +
                std::to_string(num_faces_) + " faces");
  const std::vector<Vec3> normals = vertex_normals(mesh);
  std::vector<float> data;
  data.reserve(static_cast<size_t>(num_faces_) * 36);
  for (int f = 0; f < num_faces_; ++f) {
    const Vec3 n = face_normal(mesh, f);
    Vec3 u = face_vectors[f] - face_vectors[f].dot(n) * n;
    if (!u.allFinite() || !(u.norm() > 1e-12 * face_vectors[f].norm()))
      throw Error("the field has no tangent direction on face " + std::to_string(f));
    u.normalize();
    const Vec3 w = n.cross(u);
    for (int v : mesh.triangle(f)) {
      const Vec3& p = mesh.position(v);
      const Vec3& vn = normals[v];
      data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()), float(vn.x()), float(vn.y()), float(vn.z()),
                               float(u.x()), float(u.y()), float(u.z()), float(w.x()), float(w.y()), float(w.z())});
    }
  }
  vao_ = make_vertex_array();
  vbo_ = make_buffer();
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  for (int a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 12 * sizeof(float), reinterpret_cast<void*>(3 * a * sizeof(float)));
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void LicMesh::draw() const {
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3 * num_faces_);
  glBindVertexArray(0);
}

}  // namespace bcs::web
